// The tets at chosen nodes, found when first asked for: the relaxation (node_relax.cpp) looks
// at the stars of the few nodes with a warning tet, and the elements at every node of the mesh
// would cost more than its connectivity.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace vdbmesh::detail {

class TetStars
{
public:
    /// Stars of nodes [0, nodes) of `mesh`, none found yet. Marks the nodes of hexes and
    /// pyramids, whose stars are not all tets.
    TetStars(const VolumeMesh& mesh, std::uint64_t nodes);

    /// Whether v has an element other than a tet.
    bool touchesOtherElements(std::uint32_t v) const { return mRow[v] == kOtherElements; }
    /// Whether v's tets are found (always false for a node that touchesOtherElements).
    bool found(std::uint32_t v) const { return mRow[v] < kOtherElements; }

    /// Finds the tets of each node of `nodes` not yet found (one pass over the mesh's tets).
    void find(const std::vector<std::uint32_t>& nodes);

    /// The element ids (hexes first, as MeshElements counts) of v's tets, ascending; v found.
    const std::uint32_t* begin(std::uint32_t v) const { return &mTets[mFirst[mRow[v]]]; }
    const std::uint32_t* end(std::uint32_t v) const { return &mTets[mFirst[mRow[v] + 1]]; }

private:
    static constexpr std::uint32_t kNotFound = std::numeric_limits<std::uint32_t>::max();
    static constexpr std::uint32_t kOtherElements = kNotFound - 1;

    const VolumeMesh& mMesh;
    std::vector<std::uint32_t> mRow;       // per node: its row, kNotFound or kOtherElements
    std::vector<std::uint64_t> mFirst{0};  // row r's tets are mTets[mFirst[r], mFirst[r + 1])
    std::vector<std::uint32_t> mTets;
};

}  // namespace vdbmesh::detail
