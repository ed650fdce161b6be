// Every parameter's range and their relations, checked once before any work, so that a bad
// value costs no read. The mesher's, the warp's and the relaxation's ranges are theirs
// (checkMeshParams, checkImproveParams), the relations the table's (parameter_rules.h).
#include "vdbmesh/vdbmesh.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/slabs/mesh_in_slabs.h"
#include "vdbmesh/util/errors.h"

#include <cmath>

namespace vdbmesh {

namespace {

void
checkPrepareParams(const PipelineParams::Prepare& prepare)
{
    if (prepare.minVolumeMm3 && !(*prepare.minVolumeMm3 >= 0))
        throw ParameterError("prepare.minVolumeMm3", parameterValue(*prepare.minVolumeMm3),
            "{prepare.minVolumeMm3} must be >= 0 (0 keeps every component)");
    if (prepare.islandVoxels < 0)
        throw ParameterError("prepare.islandVoxels", std::to_string(prepare.islandVoxels),
            "{prepare.islandVoxels} must be >= 0");
    if (!(prepare.islandFraction >= 0 && prepare.islandFraction <= 1))
        throw ParameterError("prepare.islandFraction", parameterValue(prepare.islandFraction),
            "{prepare.islandFraction} must be in [0, 1]");
    if (!std::isnan(prepare.hysteresisLow) && !(prepare.hysteresisLow < prepare.iso))
        throw ParameterError("prepare.hysteresisLow", parameterValue(prepare.hysteresisLow),
            "{prepare.hysteresisLow} must be below {prepare.iso}");
}

}  // namespace

void
checkParams(const PipelineParams& params)
{
    if (params.threads < 0) {
        throw ParameterError(
            "threads", std::to_string(params.threads), "{threads} must be >= 1 (0: all cores)");
    }
    checkMeshParams(mesherParams(params, params.prepare.iso));
    checkImproveParams(params.improve, params.mesh.mode);
    checkSlabs(params.mesh.slabs);
    const auto& mesh = params.mesh;
    if (mesh.order != 1 && mesh.order != 2)
        throw ParameterError(
            "mesh.order", std::to_string(mesh.order), "{mesh.order} must be 1 or 2");
    checkPrepareParams(params.prepare);
    // Which parameter needs or excludes which (parameter_rules.h).
    checkParameterRelations(params);
    const auto& fe = params.fe;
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
}

}  // namespace vdbmesh
