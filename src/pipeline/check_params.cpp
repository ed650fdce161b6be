// Every parameter's range, checked once before any work, so that a bad value costs no read.
#include "vdbmesh/vdbmesh.h"

#include "vdbmesh/errors.h"

namespace vdbmesh {

void
checkParams(const PipelineParams& params)
{
    if (params.threads < 0) throw UsageError("--threads must be >= 1 (0: all cores)");
    const auto& mesh = params.mesh;
    const auto& improve = params.improve;
    if (!(mesh.sdf >= 0 && mesh.sdf <= 1)) throw UsageError("--sdf must be in [0, 1]");
    if (!(improve.warpAlpha >= 0 && improve.warpAlpha <= kMaxWarpAlpha)) throw UsageError("--warp must be in [0, 0.5]");
    const int passes = improve.passes(mesh.mode);
    if (passes < 0 || passes > kMaxRelaxPasses) throw UsageError("--relax must be in [0, 10]");
    if (!(improve.relaxShift >= 0 && improve.relaxShift <= kMaxRelaxShift)) throw UsageError("--relax-shift must be in [0, 0.25]");
    if (mesh.order != 1 && mesh.order != 2) throw UsageError("--order must be 1 or 2");
    const auto& fe = params.fe;
    const bool materials = fe.material.has_value() || fe.boneMaterials;
    if (!fe.labelMaterials.empty() && !materials) {
        throw UsageError("--label-material needs --material or --bone-materials for the other elements");
    }
    if (fe.loadCase != LoadCase::NONE && !materials) throw UsageError("--deck needs materials: --material E,nu or --bone-materials");
    if (fe.loadCase != LoadCase::NONE && fe.solver != CcxSolver::DIRECT && params.output.dialect != InpDialect::CALCULIX) {
        throw UsageError("--solver iterative and iterative-scaling are CalculiX parameters (use --dialect calculix)");
    }
}

}  // namespace vdbmesh
