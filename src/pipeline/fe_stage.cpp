// The FE stage of vdbmesh.h: sets and surfaces always, materials and a load case when asked;
// then the checks the model needs (one component under a load) and the quality summary.
#include "pipeline/pipeline_stages.h"
#include "slabs/slab_parts.h"

#include "vdbmesh/fe/bone_materials.h"
#include "vdbmesh/fe/fe_sets.h"
#include "vdbmesh/fe/load_case.h"
#include "vdbmesh/mesh/mesh_components.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/util/errors.h"

#include <cmath>
#include <map>
#include <utility>

namespace vdbmesh::detail {

void
buildFeModel(
    Field& field, const PipelineParams& params, const Progress& progress, PipelineResult& result)
{
    progress.start(Stage::FE_MODEL);
    const auto& fe = params.fe;
    const VolumeMesh& mesh = result.mesh;
    FeModel& model = result.model;
    FeSetsParams sets;
    sets.axis = fe.axis;
    sets.bandMm = fe.bandMm;
    if (result.meshParts)
        computeFeSets(result.meshParts->blocks(), sets, std::move(*field.boundaryFaces), model);
    else if (field.boundaryFaces)
        computeFeSets(wholeMeshBlocks(mesh), sets, std::move(*field.boundaryFaces), model);
    else
        computeFeSets(mesh, sets, model);
    if (fe.material) {
        assignHomogeneousMaterial(
            result.meshSizes().elements(), (*fe.material)[0], (*fe.material)[1], model);
    } else if (fe.boneMaterials) {
        assignBoneMaterials(mesh, field.ctImage, fe.bone, model);
    }
    if (!fe.labelMaterials.empty()) {
        std::map<std::int32_t, std::pair<double, double>> perLabel;
        for (const auto& [label, m] : fe.labelMaterials)
            perLabel[parseLabel(label, result.labelNames)] = {m[0], m[1]};
        overrideLabelMaterials(mesh, perLabel, labelSetNames(result.labelNames), model);
    }
    if (fe.loadCase != LoadCase::NONE) {
        LoadParams load;
        load.loadCase = fe.loadCase;
        load.displacement = fe.displacementMm;
        load.angle = fe.angleDeg * M_PI / 180.0;
        load.plates = fe.plates;
        setLoadCase(mesh, load, model);
        model.solver = fe.solver;
    }
}

void
inspectMesh(const PipelineParams& params, const Progress& progress, PipelineResult& result)
{
    progress.start(Stage::COMPONENTS);
    result.components =
        result.meshParts ? componentSizes(result.meshParts->blocks()) : componentSizes(result.mesh);
    if (params.fe.loadCase != LoadCase::NONE && result.components.size() > 1) {
        throw UsageError(result.inputPath + ": the mesh has " +
            std::to_string(result.components.size()) +
            " components; a loose island makes the FE system singular (use {prepare.keepLargest} "
            "or {prepare.seeds})");
    }
    if (params.quality.measure && !result.quality) {  // the slabs measure their own
        progress.start(Stage::QUALITY);
        result.quality = measureMeshQuality(result.mesh);
    }
}

}  // namespace vdbmesh::detail
