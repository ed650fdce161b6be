#include "vdbmesh/pipeline/pipeline_report.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/pipeline/parameter_record.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace vdbmesh {

namespace {

nlohmann::json
partsJson(const std::vector<PrepareReport::Part>& parts, std::size_t most)
{
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < parts.size() && i < most; ++i) {
        out.push_back({{"voxels", parts[i].voxels}, {"volume_mm3", parts[i].volumeMm3},
            {"at_mm", parts[i].worldPoint}});
    }
    return out;
}

// The minimum volume given, or null: the island rule.
nlohmann::json
minVolume(const PipelineParams::Prepare& p)
{
    return p.minVolumeMm3 ? nlohmann::json(*p.minVolumeMm3) : nlohmann::json();
}

// The steps that changed the field, in the order they ran.
nlohmann::json
preparationSteps(const PipelineResult& r, const PipelineParams& params)
{
    const auto& p = params.prepare;
    nlohmann::json steps = nlohmann::json::array();
    if (r.roiBox)
        steps.push_back({{"step", "roi"}, {"index_min", (*r.roiBox)[0]},
            {"index_max", (*r.roiBox)[1]}, {"dims", r.roiDims}});
    if (r.prepared && p.voxelSizeMm)
        steps.push_back(
            {{"step", "voxel-size"}, {"spacing_mm", *p.voxelSizeMm}, {"dims", r.resampledDims}});
    if (r.prepared && p.smoothSigmaMm > 0)
        steps.push_back({{"step", "smooth"}, {"sigma_mm", p.smoothSigmaMm}});
    if (r.prepared) {
        const auto& prepared = r.preparation;
        steps.push_back({{"step", "threshold"}, {"iso", r.preparedIso},
            {"hysteresis_low",
                std::isnan(p.hysteresisLow) ? nlohmann::json() : nlohmann::json(p.hysteresisLow)},
            {"grown_voxels", prepared.grownVoxels}});
        steps.push_back({{"step", "components"}, {"largest", p.keepLargest}, {"seeds", p.seeds},
            {"min_volume_mm3", minVolume(p)}, {"island_voxels", p.islandVoxels},
            {"island_fraction", p.islandFraction}, {"minimum_voxels", prepared.islandMinimumVoxels},
            {"removed", prepared.removedComponents}});
        steps.push_back({{"step", "cavities"}, {"fill", p.fillCavities},
            {"found", prepared.cavities.size()}, {"filled", prepared.filledCavities}});
    }
    if (r.prepared && (p.closeVoxels > 0 || p.openVoxels > 0)) {
        steps.push_back({{"step", "morphology"}, {"close_voxels", p.closeVoxels},
            {"open_voxels", p.openVoxels}});
    }
    return steps;
}

nlohmann::json
feJson(const PipelineResult& r, const PipelineParams& params)
{
    const FeModel& model = r.model;
    nlohmann::json mats = nlohmann::json::array();
    std::vector<std::size_t> used(model.materials.size(), 0);
    for (auto m : model.elementMaterial) ++used[m];
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
        mats.push_back(
            {{"name", model.materials[m].name}, {"E_MPa", model.materials[m].youngsModulus},
                {"nu", model.materials[m].poissonRatio}, {"elements", used[m]}});
    }
    return {{"axis", model.axis}, {"inferior_nodes", model.inferiorNodes.size()},
        {"superior_nodes", model.superiorNodes.size()},
        {"boundary_faces", model.boundaryFaces.size()}, {"materials", mats},
        {"deck", loadCaseName(params.fe.loadCase)}, {"displacement_mm", params.fe.displacementMm},
        {"angle_deg", params.fe.angleDeg}, {"transformed", model.frame.transformed},
        {"plates", params.fe.plates}};
}

nlohmann::json
countsJson(const PipelineResult& r, const PipelineParams& params)
{
    const MeshSizes mesh = r.meshSizes();
    return {{"nodes", mesh.nodes}, {"corner_nodes", mesh.cornerNodes},
        {"edge_nodes", mesh.edgeNodes}, {"centre_nodes", mesh.centreNodes},
        {"order", params.mesh.order}, {"mid_edge_nodes", mesh.midEdgeNodes}, {"hexes", mesh.hexes},
        {"tets", mesh.tets}, {"pyramids", mesh.pyramids}, {"elements", mesh.elements()},
        {"transition_faces", mesh.transitionFaces},
        {"warp",
            {{"alpha", params.improve.warpAlpha}, {"passes", r.warp.passes},
                {"candidates", r.warp.candidates}, {"moves", r.warp.moves},
                {"removed_tets", r.warp.removedTets}}},
        {"relax",
            {{"passes", r.relax.passes}, {"split_hexes", r.relax.splitHexes},
                {"candidates", r.relax.candidates}, {"moves", r.relax.moves},
                {"boundary_moves", r.relax.boundaryMoves}}},
        {"components", r.components.size()},
        {"largest_component_elements", r.components.empty() ? 0 : r.components.front()}};
}

}  // namespace

nlohmann::json
pipelineReport(const PipelineResult& r, const PipelineParams& params, const std::string& outputPath)
{
    const auto& p = params.prepare;
    nlohmann::json report;
    report["tool"] = "vdbmesh";
    report["version"] = VDBMESH_VERSION;
    const std::string digest = r.inputDigest.valid() ? r.inputDigest.get() : std::string();
    const nlohmann::json record = meshParameterRecord(params);
    // What made the mesh, as `mesh --from-report` reads it back, and the job's identity.
    report["parameters"] = record;
    report["job_digest"] =
        digest.empty() ? nlohmann::json() : nlohmann::json(jobDigest(digest, record));
    report["input"] = {{"path", r.inputPath}, {"what", r.inputDescription}, {"sha256", digest},
        {"dims", r.dims}, {"spacing_mm", r.geometry.spacing}, {"origin_mm", r.geometry.origin},
        {"direction", r.geometry.direction}, {"minimum", r.minimum}};
    if (!p.labelsFile.empty()) {
        std::map<std::int32_t, std::uint64_t> perLabel;
        for (auto l : r.mesh.elementLabel) ++perLabel[l];
        nlohmann::json counts = nlohmann::json::object();
        for (const auto& [l, n] : perLabel) counts[std::to_string(l)] = n;
        report["labels"] = {
            {"file", p.labelsFile}, {"chosen", r.chosenLabels}, {"elements", counts}};
    }
    report["preparation"] = preparationSteps(r, params);
    if (r.quality) report["quality"] = qualityJson(*r.quality);
    report["fe"] = feJson(r, params);
    if (r.prepared) {
        const auto& prepared = r.preparation;
        std::uint64_t inside = 0, largestIsland = 0;
        for (const auto& c : prepared.components) {
            inside += c.voxels;
            if (c.voxels < prepared.islandMinimumVoxels)
                largestIsland = std::max(largestIsland, c.voxels);
        }
        report["prepare"] = {{"components", prepared.components.size()}, {"inside_voxels", inside},
            {"largest_island_voxels", largestIsland},
            {"largest_components", partsJson(prepared.components, 20)},
            {"removed_components", prepared.removedComponents},
            {"removed_voxels", prepared.removedVoxels}, {"cavities", prepared.cavities.size()},
            {"largest_cavities", partsJson(prepared.cavities, 20)},
            {"filled_cavities", prepared.filledCavities}, {"filled_voxels", prepared.filledVoxels}};
    }
    report["options"] = {{"iso", p.iso}, {"largest", p.keepLargest},
        {"min_volume_mm3", minVolume(p)}, {"fill_cavities", p.fillCavities}, {"seeds", p.seeds},
        {"sdf", params.mesh.sdf}, {"warp", params.improve.warpAlpha},
        {"relax", params.improve.passes(params.mesh.mode)},
        {"relax_shift", params.improve.relaxShift}, {"mode", elementModeName(params.mesh.mode)},
        {"dialect", inpDialectName(params.output.dialect)},
        {"space", params.output.ras ? "RAS" : "LPS"}, {"threads", r.threads},
        {"output", outputPath}};
    report["counts"] = countsJson(r, params);
    return report;
}

}  // namespace vdbmesh
