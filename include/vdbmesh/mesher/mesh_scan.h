/// @file mesh_scan.h
/// @brief The mesher: a sparse scan and an isovalue to a volume mesh (docs/design.md §1-§5).
///
/// Stages, each a TBB-parallel pass over the leaves of the cell mask (the inside voxels
/// dilated by one): classify every cell and count what it owns; an exclusive scan of the
/// per-leaf counts in the fixed leaf order gives each leaf its id ranges; number the nodes and
/// compute their world positions; emit elements straight into their final slots. No hash map
/// and no atomic: the output depends only on the input, never on the thread count.
#pragma once

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/improve/node_relax.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/vdbmesh.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh {

/// The mesher's parameters. Their defaults are the pipeline's (vdbmesh.h), so that meshScan()
/// with a default MeshParams meshes as `vdbmesh mesh` does at the same isovalue.
struct MeshParams
{
    /// Corners with value >= iso are inside.
    double iso = PipelineParams::Prepare{}.iso;
    /// Smooth-distortion factor in [0,1]: 1 puts edge nodes at the linear interpolation point
    /// (smoothest surface), 0 at edge midpoints (least distortion).
    double sdf = PipelineParams::Mesh{}.sdf;
    /// Corner warp distance as a fraction of a lattice edge (corner_warp.h): lattice points
    /// with an edge node closer than this are merged onto it where that provably keeps the
    /// mesh valid. 0: off. Not in voxel mode.
    double warpAlpha = PipelineParams::Improve{}.warpAlpha;
    /// Passes of interior-node relaxation after the warp (node_relax.h); 0: off, none:
    /// the pipeline's default for `mode`. Not in voxel mode.
    std::optional<int> relaxPasses = PipelineParams::Improve{}.relaxPasses;
    /// How far boundary nodes may move in the relaxation, in voxels; 0: the boundary stays.
    double relaxShift = PipelineParams::Improve{}.relaxShift;
    ElementMode mode = PipelineParams::Mesh{}.mode;
    /// The stages as they start (for progress and timings), and a cancel flag checked between
    /// them and between the leaves of each pass.
    Progress progress;
    /// Optional: receives one bit per TBB thread slot (index mod 64) that ran part of a pass,
    /// so tests can prove that several threads took part.
    std::atomic<std::uint64_t>* threadSlotsSeen = nullptr;
    /// Optional: receives what the warp did (warpAlpha > 0).
    CornerWarpReport* warpReport = nullptr;
    /// Optional: receives the lattice edge (LatticeEdge::key) of every edge node, in node
    /// order, found where the node was before the relaxation moved any (a moved node may sit
    /// nearer another edge's line).
    std::vector<std::uint64_t>* edgeNodeEdges = nullptr;
    /// Optional: receives what the relaxation did (relaxPasses > 0).
    NodeRelaxReport* relaxReport = nullptr;
    /// Refuse (MemoryLimitError) when the mesh's estimated memory exceeds this many bytes,
    /// checked after classification, before the mesh is allocated; 0: no limit (the pipeline
    /// gives the memory available, vdbmesh.h).
    std::uint64_t maxMemoryBytes = 0;

    /// The relaxation passes this run makes: relaxPasses, or the pipeline's default for mode.
    int passes() const { return relaxPasses ? *relaxPasses : defaultRelaxPasses(mode); }
};

/// @brief The mesher's range checks, the one place each is written (the warp's and the
/// relaxation's are theirs): sdf in [0, 1], warpAlpha in [0, kMaxWarpAlpha], relaxPasses in
/// [0, kMaxRelaxPasses], relaxShift in [0, kMaxRelaxShift], neither warp nor relaxation in
/// voxel mode.
/// @throw ParameterError naming the parameter and its value.
void checkMeshParams(const MeshParams& params);

/// @brief Meshes the region `value >= iso` of `scan`.
/// @throw EmptyMeshError if the background is inside (iso <= the scan's minimum); checkMeshParams'
/// errors; std::invalid_argument if the mesh would need more than 2^31 - 1
/// node or element ids; MemoryLimitError past params.maxMemoryBytes; CancelledError when
/// params.progress is cancelled.
VolumeMesh meshScan(const Scan& scan, const MeshParams& params);

/// @brief "hex-tet", "hex-pyramid-tet", "tet", "voxel".
const char* elementModeName(ElementMode mode);
/// @throw std::invalid_argument for an unknown name.
ElementMode parseElementMode(const std::string& name);

}  // namespace vdbmesh
