// The colours of the parallel relaxation (docs/design.md §9): nodes grouped so that the nodes
// of one colour can be judged and moved at the same time, against the same state.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

#include "vdbmesh/read/scan_geometry.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

/// A node's kind (lattice corner, edge node along x, y, z) times the 27 residues of its owning
/// voxel's index mod 3 (x fastest), in the order the mesher numbers nodes: the corners' 27
/// colours (0-26), then the edge nodes', residue by residue and within one its x, y, z edges
/// (27 + 3 residue + axis). The relaxation takes the colours in this order. Of the orders
/// tried it keeps the L3 CT's volume best (-0.20% after the default passes, as the former
/// one-thread pass in id order -0.18%) with 0.51% warnings; each residue's corner and edges
/// together left 0.46% but moved the boundary more (-0.28%).
constexpr int kNodeColours = 4 * 27;
/// The colour of nodes that never move (cell centres).
constexpr std::uint8_t kFixedNode = kNodeColours;

/// @brief Every node's colour, found where the mesher put it (before any node moves): a
/// corner node by its lattice point, an edge node by its edge's lower voxel and its axis,
/// cell centres kFixedNode.
std::vector<std::uint8_t> latticeColours(const VolumeMesh& mesh, const ScanGeometry& geometry);

/// @brief The colour a node takes when a warp merges the lattice point with key `point`
/// (lattice_edge.h) and the nodes `merged` into it: that point's corner colour, since its star
/// is now the point's (`merged` begins with the point's corner node when `withCorner`). When
/// a merged node had itself taken a point's colour in an earlier merge, the new star reaches
/// beyond the point's cells, which no colour allows: the node then stays where it is
/// (kFixedNode).
std::uint8_t mergedNodeColour(std::uint64_t point, const std::vector<std::uint8_t>& colours,
    const std::vector<std::uint32_t>& merged, bool withCorner);

/// @brief Nodes [0, nodeEnd) by colour: colour c's are nodes[first[c], first[c + 1]), in id
/// order.
struct ColourClasses
{
    std::vector<std::uint32_t> first;
    std::vector<std::uint32_t> nodes;
};

/// @brief Groups nodes [0, nodeEnd) by `colours` and checks what the relaxation relies on:
/// no tet holds two nodes of one colour. Two nodes of one colour own voxels a multiple of 3
/// apart on every axis, and a node's star lies in the cells whose lowest corner is its voxel or
/// one below on every axis, so their stars then share no element and lie a whole cell apart.
/// @throw std::logic_error when some tet holds two nodes of one colour (a node that was not
/// where the mesher put it when it was coloured).
ColourClasses colourClasses(
    const VolumeMesh& mesh, const std::vector<std::uint8_t>& colours, std::uint64_t nodeEnd);

}  // namespace vdbmesh::detail
