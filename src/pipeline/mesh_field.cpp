// The mesh stage of vdbmesh.h: the mesher with its improvements, then what the elements carry.
#include "pipeline/pipeline_stages.h"
#include "slabs/slab_parts.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/classification_grids.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/label_map.h"
#include "vdbmesh/slabs/mesh_in_slabs.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/memory_guard.h"
#include "vdbmesh/util/release_memory.h"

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
    mesher.memoryPlan.improve = params.improve.passes(params.mesh.mode) > 0;
    mesher.memoryPlan.quality = params.quality.measure;
    mesher.memoryPlan.model = true;
    mesher.memoryPlan.order = params.mesh.order;
    mesher.memoryPlan.wholeAfterSlabs = detail::wholeAfterSlabs(params);
    mesher.idLimit = params.mesh.idLimit;
    return mesher;
}

EmptyResultError::EmptyResultError(
    const std::string& text, std::shared_ptr<PipelineResult> partialResult)
    : EmptyMeshError(text), partial(std::move(partialResult))
{}

}  // namespace vdbmesh

namespace vdbmesh::detail {

namespace {

// Why nothing is left to mesh: the step that removed what the threshold found, or the
// threshold itself.
std::string
emptyMeshReason(const PipelineResult& result, const PipelineParams& params)
{
    const PrepareReport& found = result.preparation;
    std::ostringstream s;
    if (result.prepared && !found.components.empty() &&
        found.removedComponents == found.components.size()) {
        const PrepareReport::Part& largest = found.components.front();
        s << "the clean-up removed all " << found.components.size() << " component(s) found at iso "
          << result.preparedIso << " (the largest " << largest.voxels << " voxels, "
          << largest.volumeMm3 << " mm^3) as islands: ";
        if (params.prepare.minVolumeMm3)
            s << "each is under {prepare.minVolumeMm3} " << *params.prepare.minVolumeMm3
              << " mm^3 (lower it; 0 keeps every component)";
        else
            s << "each has fewer than " << found.islandMinimumVoxels
              << " voxels, the island rule's minimum (lower {prepare.islandVoxels}, or give "
                 "{prepare.minVolumeMm3})";
        return s.str();
    }
    s << "no voxel" << (result.roiBox ? " of the region of interest" : "") << " has a value >= iso "
      << result.meshedIso << "; nothing to mesh (lower {prepare.iso}, or {mesh.allowEmpty})";
    return s.str();
}

}  // namespace

bool
wholeAfterSlabs(const PipelineParams& params)
{
    const auto& fe = params.fe;
    return !params.prepare.labelsFile.empty() || params.mesh.order == 2 || fe.boneMaterials ||
        !fe.labelMaterials.empty() || fe.loadCase != LoadCase::NONE;
}

void
meshField(
    Field& field, const PipelineParams& params, const Progress& progress, PipelineResult& result)
{
    MeshParams mesher = mesherParams(params, result.meshedIso);
    mesher.progress = progress;
    if (!params.output.gridsPath.empty()) {
        // Before meshing: the grids help most when the mesh fails.
        progress.start(Stage::GRIDS);
        writeClassificationGrids(params.output.gridsPath, field.scan, result.meshedIso);
    }
    const std::string& input = result.inputPath;
    const std::uint64_t gridBytes = result.gridBytes = field.scan.grid->memUsage();
    // What the read and the preparation freed goes back first: the estimate below counts from
    // what the process holds, and big arrays would not reuse those pages anyway.
    releaseFreedMemory();
    ImproveReport improved;
    // What needs the whole mesh after the slabs; without it, the mesh stays in their parts.
    const bool wholeAfterSlabs = detail::wholeAfterSlabs(params);
    const auto inSlabs = [&](int count) {
        SlabSummaries summaries;
        summaries.quality = params.quality.measure;
        summaries.quadratic = params.mesh.order == 2;
        summaries.boundaryFaces = true;
        SlabbedMesh slabbed = meshSlabs(
            field.scan, mesher, params.improve, count, params.mesh.spillDirectory, -1, summaries);
        // The mesh is read back where the scan's values are gone: nothing after reads them.
        field.scan.grid.reset();
        releaseFreedMemory();
        result.mesh = std::move(slabbed.mesh);
        result.meshParts = std::move(slabbed.parts);
        if (wholeAfterSlabs) assembleMesh(result);
        result.quality = std::move(slabbed.quality);
        field.boundaryFaces = std::move(slabbed.boundaryFaces);
        improved = slabbed.improved;
        result.slabs = slabbed.slabs;
        result.slabGhostCells = slabbed.ghostCells;
        result.memoryEstimateBytes = slabbed.estimateBytes;
    };
    try {
        if (params.mesh.slabs > 0) {
            inSlabs(params.mesh.slabs);
        } else {
            try {
                result.mesh = meshScan(field.scan, mesher);
            } catch (const MemoryLimitError& whole) {
                // Too big whole: in as few slabs as fit, where slabs can run at all.
                if (params.mesh.mode == ElementMode::VOXEL || params.improve.warpAlpha > 0.0) throw;
                inSlabs(0);
                result.slabsWhy = "the whole mesh needs about " + roundedMiB(whole.estimatedBytes) +
                    " MiB, more than the limit of " + roundedMiB(whole.limitBytes) +
                    " MiB: meshed in " + std::to_string(result.slabs) + " slabs (about " +
                    roundedMiB(result.memoryEstimateBytes) + " MiB)";
            }
        }
    } catch (const EmptyMeshError& e) {
        throw EmptyMeshError(input + ": " + e.text());
    } catch (const MemoryLimitError& e) {
        throw MemoryLimitError(input + ": " + e.text(), e.estimatedBytes, e.limitBytes);
    }
    const VolumeMesh& meshed = result.mesh;
    if (result.slabs == 0) {
        result.memoryEstimateBytes =
            estimateRunBytes({meshed.nodeCount(), meshed.edgeNodes, meshed.hexCount(),
                                 meshed.tetCount(), meshed.pyramidCount()},
                gridBytes, mesher.memoryPlan);
    }
    // Nothing after the mesher reads the scan's values: their memory goes to the stages below.
    field.scan.grid.reset();
    releaseFreedMemory();
    VolumeMesh& mesh = result.mesh;
    if (result.slabs == 0)
        improved =
            improveMesh(mesh, field.scan.geometry, params.mesh.mode, params.improve, progress);
    result.warp = improved.warp;
    result.relax = improved.relax;
    if (!params.prepare.labelsFile.empty())
        assignElementLabels(mesh, field.labelGrid, field.gridLabels, result.chosenLabels);
    if (params.output.ras) {
        if (result.meshParts)
            result.meshParts->ras = true;
        else
            convertToRas(mesh);
    }
    if (result.meshSizes().elements() == 0 && !params.mesh.allowEmpty) {
        // When the clean-up removed what the threshold found, the run's findings go with the
        // error, for a report; with nothing at the threshold there is nothing to report.
        const std::string message = input + ": " + emptyMeshReason(result, params);
        if (result.prepared && !result.preparation.components.empty())
            throw EmptyResultError(message, std::make_shared<PipelineResult>(result));
        throw EmptyMeshError(message);
    }
    if (params.mesh.order == 2) {
        progress.start(Stage::ORDER_2);
        elevateToQuadratic(mesh);
    }
}

}  // namespace vdbmesh::detail
