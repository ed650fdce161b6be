/// @file volume_mesh.h
/// @brief A finite-element mesh in plain arrays, as the mesher makes it and writers take it.
#pragma once

#include <cstdint>
#include <vector>

namespace vdbmesh {

/// @brief How cells become elements (docs/design.md §3).
enum class ElementMode : std::uint8_t {
    HEX_TET,          ///< the paper's: hexes inside, table tets in cut cells
    HEX_PYRAMID_TET,  ///< conforming: full faces of cut cells kept as pyramid bases
    TET,              ///< conforming: interior hexes split into 6 Kuhn tets
    VOXEL,            ///< the conventional staircase: one hex per inside voxel
};

/// @brief How many elements of each kind.
struct ElementCounts
{
    std::uint64_t hexes = 0, tets = 0, pyramids = 0;
};

/// @brief Node ids are 0-based and grouped: lattice (corner) nodes [0, cornerNodes), edge
/// nodes [cornerNodes, cornerNodes + edgeNodes) (every one on the boundary surface), then
/// cell-centre nodes, then (quadratic meshes only) mid-edge nodes. Connectivity is in
/// ABAQUS/VTK order with positive volume: C3D8 hexes, C3D4 tets, C3D5 pyramids (base
/// counter-clockwise seen from the apex). Lattice, edge and centre ids are slab-major within their
/// group: by the leaf that owns the node, leaves by z, then y, then x (docs/design.md §4).
struct VolumeMesh
{
    std::vector<double> nodes;  ///< x, y, z per node, world millimetres
    std::uint64_t cornerNodes = 0, edgeNodes = 0, centreNodes = 0;

    std::vector<std::uint32_t> hexes;                         ///< 8 node ids per hex
    std::vector<std::uint32_t> tets;                          ///< 4 per tet
    std::vector<std::uint32_t> pyramids;                      ///< 5 per pyramid
    std::vector<std::uint8_t> hexCase, tetCase, pyramidCase;  ///< cell case of each element

    /// Quadratic meshes (elevateToQuadratic): one node at the middle of every element edge,
    /// shared by all elements on that edge. midEdgeKeys[i] = (a << 32) | b, a < b the edge's
    /// end nodes, ascending; its node is firstMidEdgeNode() + i. Per element, the mid-edge
    /// nodes in ABAQUS order: 12 per hex (C3D20 nodes 9-20), 6 per tet (C3D10 nodes 5-10),
    /// 8 per pyramid (base edges 01 12 23 30, then 04 14 24 34: a collapsed C3D20's 9-12, 17-20).
    std::vector<std::uint64_t> midEdgeKeys;
    std::vector<std::uint32_t> hexMidEdges, tetMidEdges, pyramidMidEdges;

    /// Optional, one per element in written order (hexes, tets, pyramids): the element's label
    /// (label-map meshing); empty when the mesh has no labels.
    std::vector<std::int32_t> elementLabel;

    /// Slab-major element order: the cells of one layer of leaves own one contiguous range of
    /// each element kind (tets split from a hex stay in its layer). layerEnds[i] is where the
    /// i-th layer with cells ends, per kind; layers from low to high z. Empty: one layer.
    std::vector<ElementCounts> layerEnds;

    /// hex-tet only: hex faces shared with a cut cell that splits them into two triangles.
    std::uint64_t transitionFaces = 0;

    std::uint64_t nodeCount() const { return nodes.size() / 3; }
    std::uint64_t hexCount() const { return hexes.size() / 8; }
    std::uint64_t tetCount() const { return tets.size() / 4; }
    std::uint64_t pyramidCount() const { return pyramids.size() / 5; }
    std::uint64_t elementCount() const { return hexCount() + tetCount() + pyramidCount(); }
    bool quadratic() const { return !midEdgeKeys.empty(); }
    std::uint64_t firstMidEdgeNode() const { return cornerNodes + edgeNodes + centreNodes; }
};

/// @brief LPS to RAS (3D Slicer's world) of nodes' x y z, or of a mesh's nodes: x and y change
/// sign. That is a rotation by 180 degrees about z, so every element keeps its orientation.
inline void
convertToRas(std::vector<double>& xyz)
{
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        xyz[i] = -xyz[i];
        xyz[i + 1] = -xyz[i + 1];
    }
}

inline void
convertToRas(VolumeMesh& mesh)
{
    convertToRas(mesh.nodes);
}

}  // namespace vdbmesh
