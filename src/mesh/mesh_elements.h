// A finished mesh's elements by one index, and the elements at every node: what the post-passes
// that move or merge nodes (corner_warp.cpp, node_relax.cpp) work on.
#pragma once

#include "vdbmesh/util/vec3.h"

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/quality/element_quality.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace vdbmesh::detail {

/// First node of a tet that a merge emptied (it is removed when the pass ends).
constexpr std::uint32_t kRemovedElement = std::numeric_limits<std::uint32_t>::max();

/// @brief A mesh's elements by one index: hexes, then tets, then pyramids.
class MeshElements
{
public:
    explicit MeshElements(VolumeMesh& mesh) : mMesh(mesh) {}

    std::uint64_t count() const { return mMesh.elementCount(); }
    bool isTet(std::uint64_t e) const
    {
        return e >= mMesh.hexCount() && e < mMesh.hexCount() + mMesh.tetCount();
    }
    int size(std::uint64_t e) const { return e < mMesh.hexCount() ? 8 : isTet(e) ? 4 : 5; }
    std::uint32_t* nodes(std::uint64_t e) const
    {
        const std::uint64_t h = mMesh.hexCount(), t = mMesh.tetCount();
        if (e < h) return &mMesh.hexes[8 * e];
        if (e < h + t) return &mMesh.tets[4 * (e - h)];
        return &mMesh.pyramids[5 * (e - h - t)];
    }
    Vec3 position(std::uint32_t v) const
    {
        return {mMesh.nodes[3 * v], mMesh.nodes[3 * v + 1], mMesh.nodes[3 * v + 2]};
    }
    void setPosition(std::uint32_t v, const Vec3& p) const
    {
        std::copy(p.begin(), p.end(), &mMesh.nodes[3 * std::size_t(v)]);
    }
    bool surfaceNode(std::uint32_t v) const
    {
        return v >= mMesh.cornerNodes && v < mMesh.cornerNodes + mMesh.edgeNodes;
    }
    /// Six times the signed volume of tet n.
    double tetVolumeOf(const std::uint32_t* n) const
    {
        return sixTetVolume(position(n[0]), position(n[1]), position(n[2]), position(n[3]));
    }
    /// Tet n's measures for the warning and error criteria (TetMeasures::WARNING_CRITERIA).
    ElementQuality tetQualityOf(const std::uint32_t* n) const
    {
        return tetQuality({position(n[0]), position(n[1]), position(n[2]), position(n[3])},
            TetMeasures::WARNING_CRITERIA);
    }
    const VolumeMesh& mesh() const { return mMesh; }

private:
    VolumeMesh& mMesh;
};

/// @brief The elements of every node, as they were when built (compressed rows). A merge only
/// replaces nodes of elements that hold a merged node, and a merged or target node never takes
/// part in a later merge of the same pass, so the rows stay right for the nodes still to come.
/// @throw std::length_error for a mesh of 2^32 elements or more.
struct NodeElements
{
    std::vector<std::uint64_t> first;
    std::vector<std::uint32_t> elements;  ///< half the bytes of 64-bit ids: 20 M for 4 M elements
    explicit NodeElements(const MeshElements& mesh);
};

}  // namespace vdbmesh::detail
