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

/// @brief How many cells along z a node's final position may depend on, for `passes` passes
/// of the relaxation after the split: the ghost depth each slab needs on both sides.
///
/// A node's move looks at nodes owned at most 2 cells away along z: its star's (1) and, for
/// a boundary node, those of the triangles the surface check can meet (a triangle stays
/// within a quarter voxel of its cell, so it meets the fan only from a cell next to the
/// star's). Within a pass the colours go lattice corners then edge nodes, each by the z
/// residue (mod 3) of the owning voxel, 0, 1, 2 (node_colours.h): a chain of moves, each seeing
/// the one before, steps between residues only upward, and a step between two nodes of one
/// residue and kind moves a multiple of 3 cells, so 0 cells here. Residue 0 -> 1 -> 2 with
/// steps of at most 2 reaches 4 cells; each kind's chain starts from what the step before
/// (the other kind, or the pass before) left within 2 cells: at most 2 + 4 + 2 + 4 = 12
/// cells a pass. The split scores tets and takes the hexes at their corners (1 cell out, 1
/// more for the transition count of the hex across a face): 2 more, and 2 for the last
/// star the owned nodes read.
int ghostCells(int relaxPasses);

}  // namespace vdbmesh::detail
