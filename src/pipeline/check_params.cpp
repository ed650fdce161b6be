// Every parameter's range, checked once before any work, so that a bad value costs no read.
// The mesher's, the warp's and the relaxation's ranges are theirs (checkMeshParams,
// checkImproveParams).
#include "vdbmesh/vdbmesh.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/util/errors.h"

#include <cmath>

namespace vdbmesh {

void
checkParams(const PipelineParams& params)
{
    if (params.threads < 0) {
        throw ParameterError(
            "threads", std::to_string(params.threads), "{threads} must be >= 1 (0: all cores)");
    }
    checkMeshParams(mesherParams(params, params.prepare.iso));
    checkImproveParams(params.improve, params.mesh.mode);
    const auto& mesh = params.mesh;
    if (mesh.order != 1 && mesh.order != 2)
        throw ParameterError(
            "mesh.order", std::to_string(mesh.order), "{mesh.order} must be 1 or 2");
    const auto& fe = params.fe;
    const bool materials = fe.material.has_value() || fe.boneMaterials;
    if (!fe.labelMaterials.empty() && !materials) {
        throw ParameterError("fe.labelMaterials", "",
            "{fe.labelMaterials} needs {fe.material} or {fe.boneMaterials} for the other elements");
    }
    if (fe.loadCase != LoadCase::NONE && !materials) {
        throw ParameterError("fe.loadCase", "",
            "{fe.loadCase} needs materials: {fe.material} E,nu or {fe.boneMaterials}");
    }
    // A deck without its magnitude would solve to a stiffness of 0 N/mm and look fine.
    if (fe.loadCase == LoadCase::COMPRESSION &&
        !(fe.displacementMm != 0 && std::isfinite(fe.displacementMm))) {
        throw ParameterError("fe.displacementMm", parameterValue(fe.displacementMm),
            "{fe.loadCase} compression needs {fe.displacementMm}: how far (mm) the superior end "
            "moves");
    }
    if (fe.loadCase == LoadCase::TORSION && !(fe.angleDeg != 0 && std::isfinite(fe.angleDeg))) {
        throw ParameterError("fe.angleDeg", parameterValue(fe.angleDeg),
            "{fe.loadCase} torsion needs {fe.angleDeg}: how far (degrees) the superior end turns");
    }
    if (fe.loadCase != LoadCase::NONE && fe.solver != CcxSolver::DIRECT &&
        params.output.dialect != InpDialect::CALCULIX) {
        throw ParameterError("fe.solver", "",
            "{fe.solver} iterative and iterative-scaling are CalculiX parameters (use "
            "{output.dialect} calculix)");
    }
}

}  // namespace vdbmesh
