/// @file improve_mesh.h
/// @brief The stage after the mesher (docs/design.md §9): the hex split, the corner warp and the
/// node relaxation, in that order, on the mesher's mesh.
///
/// In hex-tet mode with relaxation, the hexes at corners with a warning tet are first split
/// into Kuhn tets (hex corners never move), so that the warp too can move those corners; then
/// the warp (corner_warp.h, warpAlpha > 0); then the relaxation (node_relax.h, passes > 0).
/// Deterministic, like each of its steps: the same mesh and parameters give the same bytes.
#pragma once

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/improve/node_relax.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/read/scan_geometry.h"
#include "vdbmesh/vdbmesh.h"

#include <functional>

namespace vdbmesh {

/// The improvement's parameters are the pipeline's, defaults included (vdbmesh.h): an
/// ImproveParams{} improves as `vdbmesh mesh` does.
using ImproveParams = PipelineParams::Improve;

/// @brief What the improvement did.
struct ImproveReport
{
    CornerWarpReport warp;  ///< the warp's counts (warpAlpha > 0)
    NodeRelaxReport relax;  ///< the split's and the relaxation's counts (passes > 0)
};

/// @brief The improvement's range checks (each written once, in its step) and what does not
/// apply to `mode`: neither warp nor relaxation in voxel mode.
/// @throw ParameterError naming the parameter and its value.
void checkImproveParams(const ImproveParams& params, ElementMode mode);

/// @brief Improves `mesh`, made by the mesher in `mode` from a scan with `geometry`, in place.
/// @param progress its stages start as the steps do (SPLIT, WARP, RELAX); its cancel flag is
/// checked by the relaxation.
/// @param beforeRelax if given, sees the mesh after the split and the warp, before the
/// relaxation: its nodes are then final in number and order, and each surface node is still
/// on its lattice edge (the SDF sweep pairs nodes by their edge there).
/// @throw checkImproveParams' errors; std::invalid_argument for a quadratic mesh;
/// CancelledError when cancelled.
ImproveReport improveMesh(VolumeMesh& mesh, const ScanGeometry& geometry, ElementMode mode,
    const ImproveParams& params, const Progress& progress = {},
    const std::function<void(const VolumeMesh&)>& beforeRelax = {});

}  // namespace vdbmesh
