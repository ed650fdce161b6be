// The part of a mesh that a slab owns, when the improvement runs on one slab of the mesh and
// its ghost layers (slabs/slab_mesh.h), and what the improvement did there: the report counts
// only what each slab owns, so that the slabs' counts add up to those of the unsliced run.
#pragma once

#include "vdbmesh/improve/improve_mesh.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

struct SlabScope
{
    /// The owned hexes, as the mesher made them (before the split), and the owned lattice and
    /// edge nodes: ranges of the slab's mesh ids.
    std::uint64_t hexBegin = 0, hexEnd = 0;
    std::uint64_t cornerBegin = 0, cornerEnd = 0, edgeBegin = 0, edgeEnd = 0;

    /// Of the owned hexes, how many the split took and how many transition faces it added
    /// (a face is counted with the split hex it belongs to, as transitionChange counts it).
    std::uint64_t splitHexes = 0;
    std::int64_t transitionChange = 0;
    /// Per pass of the relaxation, the candidates, moves and boundary moves of owned nodes
    /// (`passes` unused): the unsliced run's passes end at the first whose moves add up to 0.
    std::vector<NodeRelaxReport> passes;

    bool ownsNode(std::uint64_t v) const
    {
        return (v >= cornerBegin && v < cornerEnd) || (v >= edgeBegin && v < edgeEnd);
    }
};

/// @brief improveMesh on a slab's mesh, counting in `scope` what it did at the owned part.
/// @throw std::invalid_argument with the warp (it merges nodes across cells; not slab-aware).
ImproveReport improveSlab(VolumeMesh& mesh, const ScanGeometry& geometry, ElementMode mode,
    const ImproveParams& params, const Progress& progress, SlabScope& scope);

}  // namespace vdbmesh::detail
