#include "mesh_command.h"

#include "allocator.h"
#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/file_hash.h"
#include "vdbmesh/atomic_file.h"
#include "vdbmesh/bone_materials.h"
#include "vdbmesh/classification_grids.h"
#include "vdbmesh/corner_warp.h"
#include "vdbmesh/interior_relax.h"
#include "vdbmesh/errors.h"
#include "vdbmesh/fe_model.h"
#include "vdbmesh/image_filters.h"
#include "vdbmesh/image_io.h"
#include "vdbmesh/label_map.h"
#include "vdbmesh/label_names.h"
#include "vdbmesh/load_scan.h"
#include "vdbmesh/memory_budget.h"
#include "vdbmesh/mesh_components.h"
#include "vdbmesh/mesh_memory.h"
#include "vdbmesh/mesh_quality.h"
#include "vdbmesh/mesh_scan.h"
#include "vdbmesh/prepare_field.h"
#include "vdbmesh/quadratic_mesh.h"
#include "vdbmesh/stream_scan.h"
#include "vdbmesh/write_mesh.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <future>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace vdbmesh::cli {

namespace {

struct MeshOptions
{
    std::string input, output, report;
    double iso = 200.0;
    double sdf = 1.0;
    double warp = 0.0;
    int relax = kRelaxNotGiven;
    double relaxShift = kDefaultRelaxShift;
    std::string mode = "hex-tet";
    std::string dialect = "abaqus";
    int order = 1;
    std::string series;
    int threads = 0;
    bool quiet = false;
    bool ras = false;
    bool allowEmpty = false;
    bool resample = false;
    bool largest = false;
    bool fillCavities = false;
    double minVolume = 20.0;
    std::vector<std::vector<double>> seeds;
    std::string labels, labelNamesFile;
    std::vector<std::string> chosenLabels;
    std::vector<int> roi;
    std::vector<double> roiMm, voxelSize;
    double smooth = 0, hysteresis = std::numeric_limits<double>::quiet_NaN();
    int close = 0, open = 0;
    std::vector<double> axis{0, 0, 1};
    double band = 1.0;
    std::vector<double> material, density{0.0, 0.001}, modulus{4730.0, 1.56};
    bool boneMaterials = false;
    int bins = 10;
    std::vector<std::string> labelMaterials;
    std::string deck;
    double displacement = 0.0;
    double angle = 0.0;   // degrees
    std::string solver = "direct";
    std::string maxMemory;   // empty: the memory available now
    bool plates = false;
    bool profile = false;
    bool noQuality = false;
    bool noStreaming = false;
    std::string grids;
    bool compress = false;
};

PrepareParams
preparationParams(const MeshOptions& opt, double iso)
{
    PrepareParams prep;
    prep.iso = iso;
    prep.keepLargest = opt.largest;
    prep.fillCavities = opt.fillCavities;
    prep.minVolumeMm3 = opt.minVolume;
    prep.hysteresisLow = opt.hysteresis;
    for (const auto& s : opt.seeds) prep.seeds.push_back({s[0], s[1], s[2]});
    return prep;
}

void
addPreparationSteps(const MeshOptions& opt, double iso, const PrepareReport& prepared, nlohmann::json& steps)
{
    steps.push_back({{"step", "threshold"}, {"iso", iso}, {"hysteresis_low", std::isnan(opt.hysteresis) ? nlohmann::json() : nlohmann::json(opt.hysteresis)},
        {"grown_voxels", prepared.grownVoxels}});
    steps.push_back({{"step", "components"}, {"largest", opt.largest}, {"seeds", opt.seeds},
        {"min_volume_mm3", opt.minVolume}, {"removed", prepared.removedComponents}});
    steps.push_back({{"step", "cavities"}, {"fill", opt.fillCavities}, {"found", prepared.cavities.size()},
        {"filled", prepared.filledCavities}});
}

// A NIfTI file meshed with no step that needs the whole image (resampling, smoothing, labels,
// hysteresis, morphology, HU materials, --grids, which writes the scan as read) is read slice
// by slice (stream_scan.h).
bool
streamsInput(const MeshOptions& opt)
{
    return !opt.noStreaming && opt.grids.empty() && opt.roi.empty() && opt.roiMm.empty() && opt.voxelSize.empty() && opt.smooth <= 0 &&
           opt.labels.empty() && std::isnan(opt.hysteresis) && opt.close <= 0 && opt.open <= 0 && !opt.boneMaterials &&
           opt.series.empty() && !opt.resample && canStreamScan(opt.input);
}

// "N=E,nu" -> label and its (E, nu).
std::map<std::int32_t, std::pair<double, double>>
parseLabelMaterials(const std::vector<std::string>& items, const std::map<std::int32_t, std::string>& names)
{
    std::map<std::int32_t, std::pair<double, double>> out;
    for (const auto& item : items) {
        const auto eq = item.find('='), comma = item.find(',', eq == std::string::npos ? 0 : eq);
        if (eq == std::string::npos || comma == std::string::npos) {
            throw UsageError("--label-material " + item + ": expected N=E,nu");
        }
        try {
            out[parseLabel(item.substr(0, eq), names)] = {std::stod(item.substr(eq + 1, comma - eq - 1)), std::stod(item.substr(comma + 1))};
        } catch (const std::logic_error&) {
            throw UsageError("--label-material " + item + ": expected N=E,nu");
        }
    }
    return out;
}

nlohmann::json
partsJson(const std::vector<PrepareReport::Part>& parts, std::size_t most)
{
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < parts.size() && i < most; ++i) {
        out.push_back({{"voxels", parts[i].voxels}, {"volume_mm3", parts[i].volumeMm3}, {"at_mm", parts[i].worldPoint}});
    }
    return out;
}

// The analysis always runs on dense input (it is cheap and the report lists what it finds);
// it changes the field only when an option asks for it.
bool
wantsPreparation(const MeshOptions&)
{
    return true;
}

// "8G", "512M", "100k", "123456" (bytes); 0 disables the limit.
std::uint64_t
parseByteSize(const std::string& text)
{
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::logic_error&) {
        used = 0;
    }
    const std::string unit = text.substr(used);
    const double scale = unit.empty() || unit == "B" ? 1.0 : unit == "k" || unit == "K" ? 1024.0 : unit == "M" ? 1048576.0
                       : unit == "G" ? 1073741824.0 : unit == "T" ? 1099511627776.0 : -1.0;
    if (used == 0 || scale < 0 || !(v >= 0)) throw UsageError("--max-memory " + text + ": expected bytes, or a number with K, M, G or T");
    return std::uint64_t(v * scale);
}

std::string
formatNumber(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string
labelText(const MeshOptions& opt)
{
    if (opt.labels.empty()) return "";
    std::string s = " labels=" + opt.labels + " label=";
    for (std::size_t i = 0; i < opt.chosenLabels.size(); ++i) s += (i ? "," : "") + opt.chosenLabels[i];
    return s + (opt.chosenLabels.empty() ? "all" : "");
}

std::string
seedText(const std::vector<std::vector<double>>& seeds)
{
    std::string s;
    for (const auto& p : seeds) s += " seed=" + formatNumber(p[0]) + "," + formatNumber(p[1]) + "," + formatNumber(p[2]);
    return s;
}

int
runMesh(const MeshOptions& opt)
{
    const double startupSeconds = secondsSinceProcessStart(), startupCpu = processCpuSeconds();
    const ElementMode mode = parseElementMode(opt.mode);
    const InpDialect dialect = parseInpDialect(opt.dialect);
    if (!isMeshFileExtension(opt.output)) {
        throw UsageError(opt.output + ": unknown mesh format (" + std::string(kMeshFormatsHint) + ")");
    }
    if (opt.threads < 0) throw UsageError("--threads must be >= 1 (0: all cores)");
    if (opt.compress && (opt.output.size() < 4 || opt.output.compare(opt.output.size() - 4, 4, ".vtu") != 0)) {
        throw UsageError("--compress applies to .vtu output only");
    }
    if (!(opt.sdf >= 0 && opt.sdf <= 1)) throw UsageError("--sdf must be in [0, 1]");
    if (!(opt.warp >= 0 && opt.warp <= kMaxWarpAlpha)) throw UsageError("--warp must be in [0, 0.5]");
    const int relax = opt.relax == kRelaxNotGiven ? defaultRelaxPasses(mode) : opt.relax;
    if (relax < 0 || relax > kMaxRelaxPasses) throw UsageError("--relax must be in [0, 10]");
    if (!(opt.relaxShift >= 0 && opt.relaxShift <= kMaxRelaxShift)) throw UsageError("--relax-shift must be in [0, 0.25]");
    if (opt.order != 1 && opt.order != 2) throw UsageError("--order must be 1 or 2");
    // Fail on an unwritable output before the work, not after it.
    requireWritable(opt.output);
    if (!opt.report.empty()) requireWritable(opt.report);
    if (!opt.grids.empty()) {
        if (!isVdbPath(opt.grids)) throw UsageError("--grids " + opt.grids + ": expected a .vdb file");
        requireWritable(opt.grids);
    }
    const int threads = opt.threads > 0 ? opt.threads : tbb::info::default_concurrency();
    // Both: the arena asks for `threads` slots, the global limit lets more than the core count run.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    tbb::task_arena arena(threads);

    StageTimer timer(progressWanted(opt.quiet));
    {
        // Loading the program and its libraries, before any stage: part of what a user waits for.
        StageRecord startup;
        startup.name = "startup";
        startup.wallSeconds = startupSeconds;
        startup.cpuSeconds = startupCpu;
        startup.peakRssMb = peakRssMb();
        timer.addFinished(startup);
    }
    // The provenance hash reads the whole input once more, on its own thread. SHA-256 is
    // serial and takes a core for 0.6 s a GB, longer than the streamed read of the same scan, so
    // it is waited for only when the heading is written: the mesher runs beside it meanwhile.
    std::future<std::string> inputHash = std::async(std::launch::async, [input = opt.input] { return sha256File(input); });
    timer.start("read");
    LoadOptions load;
    load.seriesUid = opt.series;
    load.resampleSlices = opt.resample;
    std::string what;
    double iso = opt.iso;   // with --labels or morphology: 0, the zero level of a mask's signed distance
    nlohmann::json steps = nlohmann::json::array();
    DenseImage ctImage;
    std::vector<std::int32_t> gridLabels, chosen;
    const std::map<std::int32_t, std::string> labelNames =
        opt.labelNamesFile.empty() ? std::map<std::int32_t, std::string>() : readLabelNames(opt.labelNamesFile);
    DenseImage labelGrid;   // the geometry the labels live on (the scan's grid)
    PrepareReport prepared;
    bool didPrepare = false;
    Scan scan;
    if (isVdbPath(opt.input)) {
        if (opt.largest || opt.fillCavities || !opt.seeds.empty()) {
            throw UsageError("--largest, --seed and --fill-cavities are not available for .vdb input yet");
        }
        scan = loadScan(opt.input, load, &what);
    } else if (streamsInput(opt)) {
        // Slice by slice into the grid, cleaned up there: the same mesh without the dense image.
        StreamedScan streamed = streamScan(opt.input, preparationParams(opt, iso), [&](const std::string& stage) { timer.start(stage); });
        scan = std::move(streamed.scan);
        prepared = std::move(streamed.report);
        didPrepare = true;
        what = "image file";
        addPreparationSteps(opt, iso, prepared, steps);
    } else {
        DenseImage image = loadImage(opt.input, load, &what);
        // Field preparation, in DESIGN order; each step applied is recorded.
        if (!opt.roi.empty() || !opt.roiMm.empty()) {
            timer.start("roi");
            std::array<int, 3> lo, hi;
            if (!opt.roi.empty()) {
                lo = {opt.roi[0], opt.roi[1], opt.roi[2]};
                hi = {opt.roi[3], opt.roi[4], opt.roi[5]};
            } else {
                worldBoxToIndexBox(image, {opt.roiMm[0], opt.roiMm[1], opt.roiMm[2]}, {opt.roiMm[3], opt.roiMm[4], opt.roiMm[5]}, lo, hi);
            }
            image = cropImage(image, lo, hi);
            steps.push_back({{"step", "roi"}, {"index_min", lo}, {"index_max", hi}, {"dims", image.dims}});
        }
        if (!opt.voxelSize.empty()) {
            timer.start("resample");
            const std::array<double, 3> s = opt.voxelSize.size() == 1
                                                ? std::array<double, 3>{opt.voxelSize[0], opt.voxelSize[0], opt.voxelSize[0]}
                                                : std::array<double, 3>{opt.voxelSize[0], opt.voxelSize[1], opt.voxelSize[2]};
            image = resampleImage(image, s);
            steps.push_back({{"step", "voxel-size"}, {"spacing_mm", s}, {"dims", image.dims}});
        }
        if (opt.boneMaterials) ctImage = image;   // HU for materials, before smoothing and masks
        if (opt.smooth > 0) {
            timer.start("smooth");
            image = smoothImage(image, opt.smooth);
            steps.push_back({{"step", "smooth"}, {"sigma_mm", opt.smooth}});
        }
        if (!opt.labels.empty()) {
            // The chosen labels, resampled onto the scan's grid, meshed as one body at the
            // zero level of their smooth signed distance.
            timer.start("labels");
            const DenseImage labelImage = readImage(opt.labels);
            gridLabels = labelsOnGrid(labelImage, image);
            for (const auto& text : opt.chosenLabels) chosen.push_back(parseLabel(text, labelNames));
            std::map<std::int32_t, std::uint64_t> present;
            for (auto l : gridLabels) {
                if (l != 0) ++present[l];
            }
            if (chosen.empty()) {
                for (const auto& [l, n] : present) chosen.push_back(l);
            }
            if (chosen.empty()) throw InputError(opt.labels + ": no nonzero label inside the scan's region");
            for (auto l : chosen) {
                if (!present.count(l)) {
                    std::string list;
                    for (const auto& [p, n] : present) list += (list.empty() ? "" : ",") + std::to_string(p);
                    throw InputError(opt.labels + ": label " + std::to_string(l) + " does not occur in the scan's region (present: " + list + ")");
                }
            }
            std::vector<std::uint8_t> mask(gridLabels.size());
            for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = std::find(chosen.begin(), chosen.end(), gridLabels[i]) != chosen.end();
            labelGrid = image;
            labelGrid.values.clear();
            image = signedDistanceOfMask(image, mask);
            iso = 0.0;
        }
        if (wantsPreparation(opt)) {
            timer.start("prepare");
            prepared = prepareField(image, preparationParams(opt, iso));
            didPrepare = true;
            addPreparationSteps(opt, iso, prepared, steps);
        }
        if (opt.close > 0 || opt.open > 0) {
            // Morphology makes a mask; a mask is meshed through its smooth signed distance.
            timer.start("morphology");
            std::vector<std::uint8_t> mask(image.values.size());
            for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = double(image.values[i]) >= iso;
            if (opt.close > 0) mask = closeOrOpenMask(image, mask, opt.close);
            if (opt.open > 0) mask = closeOrOpenMask(image, mask, -opt.open);
            image = signedDistanceOfMask(image, mask);
            iso = 0.0;
            steps.push_back({{"step", "morphology"}, {"close_voxels", opt.close}, {"open_voxels", opt.open}});
        }
        timer.start("grid");
        scan = denseToScan(image);
    }
    const auto dims = scan.indexBox.dim();

    MeshParams params;
    params.iso = iso;
    params.sdf = opt.sdf;
    params.warpAlpha = opt.warp;
    CornerWarpReport warpReport;
    params.warpReport = &warpReport;
    params.relaxPasses = relax;
    params.relaxShift = opt.relaxShift;
    InteriorRelaxReport relaxReport;
    params.relaxReport = &relaxReport;
    params.mode = mode;
    params.onStage = [&](const std::string& name) { timer.start(name); };
    params.maxMemoryBytes = opt.maxMemory.empty() ? availableMemoryBytes() : parseByteSize(opt.maxMemory);
    if (!opt.grids.empty()) {
        // Before meshing: the grids help most when the mesh fails.
        timer.start("grids");
        arena.execute([&] { writeClassificationGrids(opt.grids, scan, iso); });
    }
    VolumeMesh mesh;
    try {
        arena.execute([&] { mesh = meshScan(scan, params); });
    } catch (const EmptyMeshError& e) {
        throw EmptyMeshError(opt.input + ": " + e.what());
    } catch (const MemoryLimitError& e) {
        throw MemoryLimitError(opt.input + ": " + e.what());
    }
    if (!opt.labels.empty()) assignElementLabels(mesh, labelGrid, gridLabels, chosen);
    if (opt.ras) convertToRas(mesh);

    if (mesh.elementCount() == 0 && !opt.allowEmpty) {
        throw EmptyMeshError(opt.input + ": no voxel has a value >= iso " + formatNumber(iso) +
                             "; nothing to mesh (lower --iso, or --allow-empty)");
    }
    if (opt.order == 2) {
        timer.start("order 2");
        elevateToQuadratic(mesh);
    }
    // FE model: sets and surfaces always; materials and a load case when asked.
    timer.start("fe model");
    FeModel model;
    FeSetsParams sets;
    sets.axis = {opt.axis[0], opt.axis[1], opt.axis[2]};
    sets.bandMm = opt.band;
    computeFeSets(mesh, sets, model);
    const bool wantsMaterials = !opt.material.empty() || opt.boneMaterials;
    if (!opt.material.empty()) {
        if (opt.material.size() != 2) throw UsageError("--material needs E,nu");
        assignHomogeneousMaterial(mesh, opt.material[0], opt.material[1], model);
    } else if (opt.boneMaterials) {
        if (ctImage.values.empty()) throw UsageError("--bone-materials needs a scan image (not .vdb)");
        BoneMaterialParams bone;
        bone.densityIntercept = opt.density.at(0);
        bone.densitySlope = opt.density.at(1);
        bone.modulusCoefficient = opt.modulus.at(0);
        bone.modulusExponent = opt.modulus.at(1);
        bone.bins = opt.bins;
        assignBoneMaterials(mesh, ctImage, bone, model);
    }
    if (!opt.labelMaterials.empty()) {
        if (!wantsMaterials) throw UsageError("--label-material needs --material or --bone-materials for the other elements");
        overrideLabelMaterials(mesh, parseLabelMaterials(opt.labelMaterials, labelNames), model);
    }
    if (!opt.deck.empty()) {
        if (opt.deck != "compression" && opt.deck != "torsion") {
            throw UsageError("--deck " + opt.deck + ": expected compression or torsion");
        }
        if (!wantsMaterials) throw UsageError("--deck needs materials: --material E,nu or --bone-materials");
        LoadParams load;
        load.loadCase = opt.deck == "torsion" ? LoadCase::TORSION : LoadCase::COMPRESSION;
        load.displacement = opt.displacement;
        load.angle = opt.angle * M_PI / 180.0;
        load.plates = opt.plates;
        setLoadCase(mesh, load, model);
        if (opt.solver != "direct" && opt.solver != "iterative") throw UsageError("--solver must be direct or iterative");
        if (opt.solver == "iterative" && dialect != InpDialect::CALCULIX) {
            throw UsageError("--solver iterative is a CalculiX parameter (use --dialect calculix)");
        }
        model.iterativeSolver = opt.solver == "iterative";
    }

    timer.start("components");
    const auto components = componentSizes(mesh);
    if (!opt.deck.empty() && components.size() > 1) {
        throw UsageError(opt.input + ": the mesh has " + std::to_string(components.size()) +
                         " components; a loose island makes the FE system singular (use --largest or --seed)");
    }
    std::optional<MeshQuality> quality;
    if (!opt.noQuality) {
        timer.start("quality");
        quality = measureMeshQuality(cornerMeshOf(mesh));
    }
    // .inp and .vtu keep the heading whole: their digest is written into it last, so that what
    // is left of the hash overlaps the write. Other formats wait for it here.
    const bool digestLast = takesLateText(opt.output);
    std::string hash;
    if (!digestLast) {
        timer.start("input hash");
        hash = inputHash.get();
    }
    timer.start("write");
    MeshFileOptions fileOptions;
    fileOptions.dialect = dialect;
    fileOptions.compress = opt.compress;
    fileOptions.model = &model;
    for (const auto& [label, name] : labelNames) fileOptions.labelSetNames[label] = abaqusSetName(name);
    fileOptions.heading = {
        "vdbmesh " VDBMESH_VERSION,
        "input: " + opt.input + " (" + what + ") sha256 " + (digestLast ? kLateTextPlaceholder : hash),
        "options: iso=" + formatNumber(opt.iso) + " sdf=" + formatNumber(opt.sdf) + (opt.warp > 0 ? " warp=" + formatNumber(opt.warp) : "") +
            (relax > 0 ? " relax=" + std::to_string(relax) + " relax-shift=" + formatNumber(opt.relaxShift) : "") + " mode=" +
            elementModeName(mode) + (opt.order == 2 ? " order=2" : "") + " dialect=" + inpDialectName(dialect) + " space=" + (opt.ras ? "RAS" : "LPS") +
            " largest=" + (opt.largest ? "yes" : "no") + " min-volume=" + formatNumber(opt.minVolume) +
            " fill-cavities=" + (opt.fillCavities ? "yes" : "no") + seedText(opt.seeds) + labelText(opt),
    };
    if (digestLast) {
        fileOptions.lateText = [&] {
            timer.start("input hash");   // the wait, and the rename after it
            hash = inputHash.get();
            return hash;
        };
    }
    writeMesh(opt.output, mesh, fileOptions);
    timer.stop();

    nlohmann::json report;
    report["tool"] = "vdbmesh";
    report["version"] = VDBMESH_VERSION;
    report["input"] = {{"path", opt.input}, {"what", what}, {"sha256", hash},
        {"dims", {dims.x(), dims.y(), dims.z()}}, {"spacing_mm", scan.geometry.spacing},
        {"origin_mm", scan.geometry.origin}, {"direction", scan.geometry.direction},
        {"minimum", scan.grid->background()}};
    if (!opt.labels.empty()) {
        std::map<std::int32_t, std::uint64_t> perLabel;
        for (auto l : mesh.elementLabel) ++perLabel[l];
        nlohmann::json counts = nlohmann::json::object();
        for (const auto& [l, n] : perLabel) counts[std::to_string(l)] = n;
        report["labels"] = {{"file", opt.labels}, {"chosen", chosen}, {"elements", counts}};
    }
    report["preparation"] = steps;
    if (quality) report["quality"] = qualityJson(*quality);
    {
        nlohmann::json mats = nlohmann::json::array();
        std::vector<std::size_t> used(model.materials.size(), 0);
        for (auto m : model.elementMaterial) ++used[m];
        for (std::size_t m = 0; m < model.materials.size(); ++m) {
            mats.push_back({{"name", model.materials[m].name}, {"E_MPa", model.materials[m].youngsModulus},
                {"nu", model.materials[m].poissonRatio}, {"elements", used[m]}});
        }
        report["fe"] = {{"axis", model.axis}, {"inferior_nodes", model.inferiorNodes.size()},
            {"superior_nodes", model.superiorNodes.size()}, {"boundary_faces", model.boundaryFaces.size()},
            {"materials", mats}, {"deck", opt.deck.empty() ? "none" : opt.deck}, {"displacement_mm", opt.displacement}, {"angle_deg", opt.angle},
            {"transformed", model.frame.transformed}, {"plates", opt.plates}};
    }
    if (didPrepare) {
        report["prepare"] = {{"components", prepared.components.size()},
            {"largest_components", partsJson(prepared.components, 20)},
            {"removed_components", prepared.removedComponents}, {"removed_voxels", prepared.removedVoxels},
            {"cavities", prepared.cavities.size()}, {"largest_cavities", partsJson(prepared.cavities, 20)},
            {"filled_cavities", prepared.filledCavities}, {"filled_voxels", prepared.filledVoxels}};
    }
    report["options"] = {{"iso", opt.iso}, {"largest", opt.largest}, {"min_volume_mm3", opt.minVolume},
        {"fill_cavities", opt.fillCavities}, {"seeds", opt.seeds}, {"sdf", opt.sdf}, {"warp", opt.warp}, {"relax", relax}, {"relax_shift", opt.relaxShift}, {"mode", elementModeName(mode)},
        {"dialect", inpDialectName(dialect)}, {"space", opt.ras ? "RAS" : "LPS"},
        {"threads", threads}, {"output", opt.output}};
    report["counts"] = {{"nodes", mesh.nodeCount()}, {"corner_nodes", mesh.cornerNodes},
        {"edge_nodes", mesh.edgeNodes}, {"centre_nodes", mesh.centreNodes},
        {"order", opt.order}, {"mid_edge_nodes", mesh.midEdgeKeys.size()},
        {"hexes", mesh.hexCount()}, {"tets", mesh.tetCount()}, {"pyramids", mesh.pyramidCount()},
        {"elements", mesh.elementCount()}, {"transition_faces", mesh.transitionFaces},
        {"warp", {{"alpha", opt.warp}, {"passes", warpReport.passes}, {"candidates", warpReport.candidates},
                     {"moves", warpReport.moves}, {"removed_tets", warpReport.removedTets}}},
        {"relax", {{"passes", relaxReport.passes}, {"split_hexes", relaxReport.splitHexes}, {"candidates", relaxReport.candidates}, {"moves", relaxReport.moves}, {"boundary_moves", relaxReport.boundaryMoves}}},
        {"components", components.size()},
        {"largest_component_elements", components.empty() ? 0 : components.front()}};
    std::ostringstream summary;
    summary << "read      " << opt.input << " (" << what << "): " << dims.x() << "x" << dims.y() << "x" << dims.z()
            << " voxels, spacing " << scan.geometry.spacing[0] << " x " << scan.geometry.spacing[1] << " x "
            << scan.geometry.spacing[2] << " mm\n"
            << (didPrepare ? "prepared  " + std::to_string(prepared.components.size()) + " component(s), " +
                                 std::to_string(prepared.removedComponents) + " removed, " +
                                 std::to_string(prepared.cavities.size()) + " cavit(ies), " +
                                 std::to_string(prepared.filledCavities) + " filled\n"
                           : std::string())
            << "made      " << mesh.nodeCount() << " nodes, " << mesh.hexCount() << " hexes, " << mesh.tetCount()
            << " tets, " << mesh.pyramidCount() << " pyramids, " << mesh.transitionFaces << " transition faces, "
            << components.size() << " component(s)\n"
            << (quality ? "quality\n" + qualityTable(*quality) : std::string()) << "wrote     " << opt.output << "\n";
    // What each stage handled: the scan's voxels until the nodes are numbered, then elements.
    const std::uint64_t voxels = std::uint64_t(dims.x()) * dims.y() * dims.z(), nodes = mesh.nodeCount(), elements = mesh.elementCount();
    // Freeing a big mesh and grid takes measurable time; done here, it is a stage of its own
    // rather than unaccounted time after the report.
    timer.start("release");
    mesh = VolumeMesh();
    scan = Scan();
    ctImage = DenseImage();
    labelGrid = DenseImage();
    gridLabels = {};
    model = FeModel();
    timer.stop();
    for (const char* name : {"read", "roi", "resample", "smooth", "labels", "prepare", "morphology", "grid", "inside mask", "cell mask", "classify"}) {
        timer.setItems(name, voxels, "voxels");
    }
    timer.setItems("number", nodes, "nodes");
    for (const char* name : {"emit", "order 2", "fe model", "components", "quality", "write"}) timer.setItems(name, elements, "elements");

    nlohmann::json timings = nlohmann::json::object();
    for (const auto& stage : timer.stages()) timings[stage.name] = stage.wallSeconds;
    timings["total"] = timer.total();
    report["timings_s"] = timings;
    report["profile"] = profileJson(timer);
    report["allocator"] = allocatorDescription();
    report["peak_rss_mb"] = peakRssMb();
    if (!opt.report.empty()) writeJsonFile(opt.report, report);

    if (!opt.quiet) {
        std::cout << summary.str() << "time      ";
        for (const auto& stage : timer.stages()) std::cout << stage.name << " " << formatNumber(stage.wallSeconds) << " s, ";
        std::cout << "total " << formatNumber(timer.total()) << " s (" << threads << " threads)\n";
    }
    if (opt.profile) std::cout << profileTable(timer);
    return 0;
}

}  // namespace

void
addMeshCommand(CLI::App& app)
{
    auto opt = std::make_shared<MeshOptions>();
    CLI::App* cmd = app.add_subcommand("mesh", "Mesh the region value >= iso of a scan");
    cmd->add_option("input", opt->input, "Scan: .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vdb, or a DICOM directory")
        ->required();
    cmd->add_option("--series", opt->series, "DICOM: the series to read, UID or number in `info`'s list (default: the largest)");
    cmd->add_option("-o,--output", opt->output, "Mesh file: .inp (ABAQUS/CalculiX), .vtu (VTK), .msh (Gmsh 4.1), or the boundary surface as .stl / .ply")->required();
    cmd->add_option("--iso", opt->iso, "Isovalue; corners with value >= iso are inside (HU)")->capture_default_str();
    cmd->add_option("--sdf", opt->sdf, "Smooth-distortion factor in [0,1]: 1 linear edge points, 0 midpoints")
        ->capture_default_str();
    cmd->add_option("--warp", opt->warp, "Merge each lattice point with an edge node closer than this fraction of an edge onto that node, where that keeps every element valid (0: off; at most 0.5)")
        ->capture_default_str();
    cmd->add_option("--relax", opt->relax, "Passes of node relaxation: nodes step away from warning elements wherever every tet stays valid, boundary nodes at most --relax-shift from where they were (0: off; at most 10; default 3, 0 in voxel mode)");
    cmd->add_option("--relax-shift", opt->relaxShift, "How far --relax may move a boundary node, in voxels, where its new surface triangles meet no other part of the surface (0: the boundary stays; at most 0.25)")
        ->capture_default_str();
    cmd->add_option("--mode", opt->mode, "Elements: hex-tet | hex-pyramid-tet | tet | voxel")->capture_default_str();
    cmd->add_option("--order", opt->order, "Element order: 1 (C3D8, C3D4, C3D5) or 2 (C3D20R, C3D10, pyramids as collapsed C3D20R)")
        ->capture_default_str();
    cmd->add_option("--dialect", opt->dialect, "For .inp: abaqus | calculix (pyramids as collapsed C3D8)")
        ->capture_default_str();
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores); never changes the output")
        ->capture_default_str();
    cmd->add_option("--report", opt->report, "Write inputs, options, counts and timings as JSON");
    cmd->add_option("--max-memory", opt->maxMemory,
        "Refuse a mesh whose estimated memory exceeds this (e.g. 8G; 0: no limit; default: the memory available)");
    cmd->add_flag("--resample", opt->resample,
        "DICOM: interpolate uneven or missing slices onto a uniform grid at the median spacing");
    cmd->add_flag("--largest", opt->largest, "Keep only the largest connected component (18-connected)");
    cmd->add_option("--seed", opt->seeds, "Keep the components containing this world point X,Y,Z (mm, LPS); repeatable")
        ->delimiter(',')->expected(3)->allow_extra_args(false);
    cmd->add_option("--min-volume", opt->minVolume, "Drop components smaller than this (mm^3); 0 keeps all")
        ->capture_default_str();
    cmd->add_flag("--fill-cavities", opt->fillCavities, "Fill enclosed cavities (marrow spaces)");
    cmd->add_option("--roi", opt->roi, "Crop to the inclusive index box I0,J0,K0,I1,J1,K1")->delimiter(',')->expected(6);
    cmd->add_option("--roi-mm", opt->roiMm, "Crop to the world box X0,Y0,Z0,X1,Y1,Z1 (mm, LPS)")->delimiter(',')->expected(6);
    cmd->add_option("--voxel-size", opt->voxelSize, "Resample (trilinear) to S or SX,SY,SZ mm")->delimiter(',')->expected(1, 3);
    cmd->add_option("--smooth", opt->smooth, "Gaussian smoothing, sigma in mm");
    cmd->add_option("--hysteresis", opt->hysteresis,
        "Also take voxels >= LOW connected to voxels >= iso (hysteresis threshold)");
    cmd->add_option("--close", opt->close, "Morphological closing, ball radius in voxels (mesh the mask's signed distance)");
    cmd->add_option("--open", opt->open, "Morphological opening, ball radius in voxels (mesh the mask's signed distance)");
    cmd->add_option("--axis", opt->axis, "Inferior-to-superior world axis X,Y,Z (default 0,0,1: LPS superior)")
        ->delimiter(',')->expected(3)->capture_default_str();
    cmd->add_option("--band", opt->band, "INFERIOR/SUPERIOR node sets: nodes within this distance (mm) of the ends")
        ->capture_default_str();
    cmd->add_option("--material", opt->material, "One material E,nu (MPa)")->delimiter(',')->expected(2);
    cmd->add_flag("--bone-materials", opt->boneMaterials, "Materials from HU: density a + b HU, E = c rho^p, binned");
    cmd->add_option("--density", opt->density, "HU -> apparent density (g/cm^3): a,b in rho = a + b HU")
        ->delimiter(',')->expected(2)->capture_default_str();
    cmd->add_option("--modulus", opt->modulus, "Density -> E (MPa): c,p in E = c rho^p (Morgan et al. 2003, vertebra)")
        ->delimiter(',')->expected(2)->capture_default_str();
    cmd->add_option("--bins", opt->bins, "Number of bone materials")->capture_default_str();
    cmd->add_option("--label-material", opt->labelMaterials, "Material of one label, N=E,nu (repeatable)");
    cmd->add_option("--deck", opt->deck, "Write a runnable load case: compression | torsion");
    cmd->add_flag("--plates", opt->plates, "Load through rigid end plates (*RIGID BODY) instead of the end nodes themselves");
    cmd->add_option("--displacement", opt->displacement, "Compression: superior end moved this far (mm) towards inferior");
    cmd->add_option("--solver", opt->solver, "Deck's *STATIC solver: direct (ccx's default) | iterative (CalculiX: ITERATIVE CHOLESKY)")
        ->capture_default_str();
    cmd->add_option("--angle", opt->angle, "Torsion: superior end rotated this far (degrees) about the axis, right hand");
    cmd->add_option("--labels", opt->labels, "Label map (any image format; resampled onto the scan by physical point)");
    cmd->add_option("--label", opt->chosenLabels, "Labels to mesh as one body, numbers or names, e.g. 41,42 (default: all nonzero)")
        ->delimiter(',');
    cmd->add_option("--label-names", opt->labelNamesFile, "Table of label names, \"NUMBER NAME\" per line");
    cmd->add_flag("--ras", opt->ras, "Write coordinates in RAS instead of ITK's LPS");
    cmd->add_flag("--allow-empty", opt->allowEmpty, "Exit 0 and write an empty mesh when nothing is inside");
    cmd->add_flag("--compress", opt->compress, "For .vtu: zlib-compress the appended arrays (about 5x smaller on CT meshes, slower to write)");
    cmd->add_option("--grids", opt->grids,
        "Also write the grids behind the mesh to this .vdb: scan, inside corners, each cell's case (for Houdini, vdb_view)");
    cmd->add_flag("--no-quality", opt->noQuality,
        "Skip the quality summary (terminal table and the report's \"quality\"), for batch runs that do not read it");
    cmd->add_flag("--no-streaming", opt->noStreaming,
        "Read a NIfTI file whole before meshing, as other formats are, instead of slice by slice (same mesh, more memory)");
    cmd->add_flag("--profile", opt->profile,
        "Print a table of the stages: wall and CPU seconds, items per second, peak memory (also in --report)");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success (but the --profile table)");
    cmd->callback([opt]() { runMesh(*opt); });
}

}  // namespace vdbmesh::cli
