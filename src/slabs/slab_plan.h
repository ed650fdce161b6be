// How a mesh is cut into slabs along z (docs/design.md §10): slabs of whole layers of leaves,
// each owning the cells, nodes and elements of its layers, meshed and improved with ghost
// layers on both sides deep enough that what it owns comes out as in the unsliced run.
#pragma once

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

/// One layer of leaves of the cell mask (leaf origins with this z) and its elements, as the
/// mesher counts them.
struct LeafLayer
{
    int z = 0;
    std::uint64_t elements = 0;
};

/// The layers a slab owns: leaf origins with z in [zBegin, zEnd).
struct Slab
{
    int zBegin = 0, zEnd = 0;
};

/// @brief At most `count` slabs of consecutive `layers` (ascending z, at least one), cut
/// where the elements so far first reach k / count of all of them, so that the slabs hold
/// about as many elements each; fewer when there are fewer layers with elements.
std::vector<Slab> planSlabs(const std::vector<LeafLayer>& layers, int count);

/// @brief How many cells along z a difference at a slab's cut can travel in the split and
/// `relaxPasses` passes of the relaxation: the ghost depth each slab needs on both sides so
/// that its owned nodes and elements come out as in the unsliced run.
///
/// Where a slab's mesh ends it differs from the whole mesh: the cells beyond are missing, so
/// the split's corner flags there miss elements (hexes within 1 cell decide otherwise, and the
/// transition count looks 1 cell further) and the relaxation sees a boundary that is not one.
/// That starts within 2 cells of the cut. From there a difference travels only through moves
/// that see it: a lattice corner's move reads the nodes of its star, owned at most 1 cell
/// away along z; an edge node's reads its star and, through the surface check, the boundary
/// triangles that can meet its fan, 2 cells away (a triangle stays within a quarter voxel of
/// its cell, so it meets the fan only from a cell next to the star's). A pass takes the
/// corners' colours, then the edge nodes', each by the z residue (mod 3) of the owning voxel
/// in the order 0, 1, 2 (node_colours.h), and a chain of moves within one pass goes up in
/// colour: between two nodes of one kind and residue it moves a multiple of 3 cells, within
/// its reach of 1 or 2, so none; 0 -> 1 -> 2 moves +1 +1 (or -2 -2 for edge nodes); 0 -> 2
/// moves -1 (or +2). A pass is then at most: 1 (the first corner reads what the pass before
/// left) + 1 (corners 0 -> 2) + 2 (the first edge node reads a corner) + 4 (edges, -2 -2)
/// = 8 cells down, and 1 + 2 + 2 + 2 = 7 up: 8 cells a pass, 2 for the start.
int ghostCells(int relaxPasses);

}  // namespace vdbmesh::detail
