// The mesh stage of vdbmesh.h: the mesher with its improvements, then what the elements carry.
#include "pipeline/pipeline_stages.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/classification_grids.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/label_map.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/memory_guard.h"

#include <sstream>

namespace vdbmesh {

MeshParams
mesherParams(const PipelineParams& params, double iso)
{
    MeshParams mesher;
    mesher.iso = iso;
    mesher.sdf = params.mesh.sdf;
    mesher.mode = params.mesh.mode;
    mesher.maxMemoryBytes =
        params.mesh.maxMemoryBytes ? *params.mesh.maxMemoryBytes : availableMemoryBytes();
    return mesher;
}

}  // namespace vdbmesh

namespace vdbmesh::detail {

void
meshField(const Field& field, const PipelineParams& params, const Progress& progress,
    PipelineResult& result)
{
    MeshParams mesher = mesherParams(params, result.meshedIso);
    mesher.progress = progress;
    if (!params.output.gridsPath.empty()) {
        // Before meshing: the grids help most when the mesh fails.
        progress.start(Stage::GRIDS);
        writeClassificationGrids(params.output.gridsPath, field.scan, result.meshedIso);
    }
    const std::string& input = result.inputPath;
    try {
        result.mesh = meshScan(field.scan, mesher);
    } catch (const EmptyMeshError& e) {
        throw EmptyMeshError(input + ": " + e.text());
    } catch (const MemoryLimitError& e) {
        throw MemoryLimitError(input + ": " + e.text(), e.estimatedBytes, e.limitBytes);
    }
    VolumeMesh& mesh = result.mesh;
    const ImproveReport improved =
        improveMesh(mesh, field.scan.geometry, params.mesh.mode, params.improve, progress);
    result.warp = improved.warp;
    result.relax = improved.relax;
    if (!params.prepare.labelsFile.empty())
        assignElementLabels(mesh, field.labelGrid, field.gridLabels, result.chosenLabels);
    if (params.output.ras) convertToRas(mesh);
    if (mesh.elementCount() == 0 && !params.mesh.allowEmpty) {
        std::ostringstream iso;
        iso << result.meshedIso;
        throw EmptyMeshError(input + ": no voxel has a value >= iso " + iso.str() +
            "; nothing to mesh (lower {prepare.iso}, or {mesh.allowEmpty})");
    }
    if (params.mesh.order == 2) {
        progress.start(Stage::ORDER_2);
        elevateToQuadratic(mesh);
    }
}

}  // namespace vdbmesh::detail
