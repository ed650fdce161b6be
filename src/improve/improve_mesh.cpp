#include "vdbmesh/improve/improve_mesh.h"

#include "improve/coloured_passes.h"
#include "improve/hex_split.h"
#include "improve/node_colours.h"
#include "improve/slab_scope.h"

#include "vdbmesh/util/errors.h"

#include <stdexcept>
#include <string>

namespace vdbmesh {

void
checkImproveParams(const ImproveParams& params, ElementMode mode)
{
    checkWarpAlpha(params.warpAlpha);
    if (params.warpAlpha > 0.0 && mode == ElementMode::VOXEL) {
        throw ParameterError("improve.warpAlpha", parameterValue(params.warpAlpha),
            "{improve.warpAlpha} does not apply to voxel mode (its nodes are voxel corners, not a "
            "surface)");
    }
    const int passes = params.passes(mode);
    checkRelaxPasses(passes);
    checkRelaxShift(params.relaxShift);
    if (passes > 0 && mode == ElementMode::VOXEL) {
        throw ParameterError("improve.relaxPasses", std::to_string(passes),
            "{improve.relaxPasses} does not apply to voxel mode (its elements are the voxels "
            "themselves)");
    }
}

namespace {

ImproveReport
improve(VolumeMesh& mesh, const ScanGeometry& geometry, ElementMode mode,
    const ImproveParams& params, const Progress& progress,
    const std::function<void(const VolumeMesh&)>& beforeRelax, detail::SlabScope* scope)
{
    checkImproveParams(params, mode);
    const int passes = params.passes(mode);
    ImproveReport report;
    // Hex corners never move: to relax a hex-tet mesh, the hexes at corners with a warning tet
    // are split into Kuhn tets before the warp, so that the warp too can move those corners.
    std::uint64_t splitHexes = 0;
    std::vector<std::uint8_t> warningTets;  // the split's scores, for the relaxation
    if (mode == ElementMode::HEX_TET && passes > 0) {
        progress.start(Stage::SPLIT);
        splitHexes = detail::splitHexesAtWarningCorners(mesh, geometry, &warningTets, scope);
    }
    // The relaxation's colours are found before the warp moves any node (coloured_passes.h).
    std::vector<std::uint8_t> colours;
    if (passes > 0) colours = detail::latticeColours(mesh, geometry);
    if (params.warpAlpha > 0.0) {
        progress.start(Stage::WARP);
        CornerWarpParams warp;
        warp.alpha = params.warpAlpha;
        warp.geometry = geometry;
        report.warp = passes > 0 ? detail::warpCornersOntoSurface(mesh, warp, colours)
                                 : warpCornersOntoSurface(mesh, warp);
    }
    if (beforeRelax) beforeRelax(mesh);
    if (passes > 0) {
        progress.start(Stage::RELAX);
        NodeRelaxParams relax;
        relax.passes = passes;
        relax.splitHexes =
            mode == ElementMode::HEX_TET && params.warpAlpha > 0.0;  // the warp's new warnings
        relax.geometry = geometry;
        relax.boundaryShift = params.relaxShift;
        relax.progress.cancel = progress.cancel;
        // The warp changes tets: its mesh is scored afresh.
        report.relax = detail::relaxNodes(
            mesh, relax, colours, params.warpAlpha > 0.0 ? nullptr : &warningTets, scope);
        report.relax.splitHexes += splitHexes;
    }
    return report;
}

}  // namespace

ImproveReport
improveMesh(VolumeMesh& mesh, const ScanGeometry& geometry, ElementMode mode,
    const ImproveParams& params, const Progress& progress,
    const std::function<void(const VolumeMesh&)>& beforeRelax)
{
    return improve(mesh, geometry, mode, params, progress, beforeRelax, nullptr);
}

namespace detail {

ImproveReport
improveSlab(VolumeMesh& mesh, const ScanGeometry& geometry, ElementMode mode,
    const ImproveParams& params, const Progress& progress, SlabScope& scope)
{
    if (params.warpAlpha > 0.0)
        throw std::invalid_argument("the corner warp does not run slab by slab");
    return improve(mesh, geometry, mode, params, progress, {}, &scope);
}

}  // namespace detail

}  // namespace vdbmesh
