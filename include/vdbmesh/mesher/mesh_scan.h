/// @file mesh_scan.h
/// @brief The mesher: a sparse scan and an isovalue to a volume mesh (docs/design.md §1-§5).
///
/// Kernels (src/mesher/mesher_kernels.h), each a TBB-parallel pass over the leaves of the cell
/// mask (the inside voxels dilated by one) but the scan: classify every cell and count what it
/// owns; an exclusive scan of the per-leaf counts in the fixed leaf order gives each leaf its id
/// ranges; number the nodes and compute their world positions; emit elements straight into
/// their final slots. No hash map and no atomic: the output depends only on the input, never on
/// the thread count. The improvement after it is a stage of its own (improve_mesh.h).
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/vdbmesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh {

/// The mesher's parameters. Their defaults are the pipeline's (vdbmesh.h), so that meshScan()
/// with a default MeshParams, then improveMesh() with a default ImproveParams
/// (improve_mesh.h), mesh as `vdbmesh mesh` does at the same isovalue.
struct MeshParams
{
    /// Corners with value >= iso are inside.
    double iso = PipelineParams::Prepare{}.iso;
    /// Smooth-distortion factor in [0,1]: 1 puts edge nodes at the linear interpolation point
    /// (smoothest surface), 0 at edge midpoints (least distortion).
    double sdf = PipelineParams::Mesh{}.sdf;
    ElementMode mode = PipelineParams::Mesh{}.mode;
    /// The stages as they start (for progress and timings), and a cancel flag checked between
    /// them and between the leaves of each pass.
    Progress progress;
    /// Refuse (MemoryLimitError) when the mesh's estimated memory exceeds this many bytes,
    /// checked after classification, before the mesh is allocated; 0: no limit (the pipeline
    /// gives the memory available, vdbmesh.h).
    std::uint64_t maxMemoryBytes = 0;
    /// The stages that will run on the mesh, for the estimate (mesh_memory_guard.h).
    MeshMemoryPlan memoryPlan;
    /// Refuse (UsageError) more nodes or elements than this, after classification.
    IdLimit idLimit;
};

/// @brief The mesher's range check, the one place it is written: sdf in [0, 1].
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
