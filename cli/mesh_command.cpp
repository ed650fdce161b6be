// `vdbmesh mesh`: options to PipelineParams, the library's pipeline (vdbmesh.h), then the
// summary, the report and the profile. The defaults shown by --help are the library's.
#include "mesh_command.h"

#include "allocator.h"
#include "option_names.h"
#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/pipeline/parameter_record.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/pipeline/pipeline_report.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/vdbmesh.h"
#include "vdbmesh/write/write_mesh.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace vdbmesh::cli {

namespace {

// What the options hold: PipelineParams where an option maps onto a field as it is, the
// option's own text where it is parsed first.
struct MeshOptions
{
    PipelineParams params;
    std::string input, output, report, fromReport;
    std::string mode = elementModeName(PipelineParams{}.mesh.mode);
    std::string dialect = inpDialectName(PipelineParams{}.output.dialect);
    std::vector<std::vector<double>> seeds;
    std::vector<int> roi;
    std::vector<double> roiMm, voxelSize, material;
    std::vector<double> axis = [] {
        const auto a = PipelineParams{}.fe.axis;  // one object: begin and end of the same array
        return std::vector<double>(a.begin(), a.end());
    }();
    std::vector<double> density{
        PipelineParams{}.fe.bone.densityIntercept, PipelineParams{}.fe.bone.densitySlope};
    std::vector<double> modulus{
        PipelineParams{}.fe.bone.modulusCoefficient, PipelineParams{}.fe.bone.modulusExponent};
    std::vector<std::string> labelMaterials;
    std::string deck, solver = ccxSolverName(PipelineParams{}.fe.solver);
    std::string maxMemory;  // empty: the memory available now
    bool quiet = false, profile = false, noQuality = false, noStreaming = false;
    bool densityGiven = false;  // --density: the values' own calibration, HU or not
};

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
    const double scale = unit.empty() || unit == "B" ? 1.0
        : unit == "k" || unit == "K"                 ? 1024.0
        : unit == "M"                                ? 1048576.0
        : unit == "G"                                ? 1073741824.0
        : unit == "T"                                ? 1099511627776.0
                                                     : -1.0;
    if (used == 0 || scale < 0 || !(v >= 0))
        throw UsageError(
            "--max-memory " + text + ": expected bytes, or a number with K, M, G or T");
    return std::uint64_t(v * scale);
}

// "N=E,nu" -> label text and its {E, nu}.
std::vector<std::pair<std::string, std::array<double, 2>>>
parseLabelMaterials(const std::vector<std::string>& items)
{
    std::vector<std::pair<std::string, std::array<double, 2>>> out;
    for (const auto& item : items) {
        const auto eq = item.find('='), comma = item.find(',', eq == std::string::npos ? 0 : eq);
        if (eq == std::string::npos || comma == std::string::npos) {
            throw UsageError("--label-material " + item + ": expected N=E,nu");
        }
        try {
            out.push_back({item.substr(0, eq),
                {std::stod(item.substr(eq + 1, comma - eq - 1)),
                    std::stod(item.substr(comma + 1))}});
        } catch (const std::logic_error&) {
            throw UsageError("--label-material " + item + ": expected N=E,nu");
        }
    }
    return out;
}

LoadCase
parseDeck(const std::string& deck)
{
    if (deck.empty()) return LoadCase::NONE;
    if (deck == "compression") return LoadCase::COMPRESSION;
    if (deck == "torsion") return LoadCase::TORSION;
    throw UsageError("--deck " + deck + ": expected compression or torsion");
}

CcxSolver
parseSolver(const std::string& solver)
{
    try {
        return parseCcxSolver(solver);
    } catch (const UsageError&) {
        throw UsageError(
            "--solver " + solver + ": expected direct, iterative or iterative-scaling");
    }
}

// The options parsed first, into the fields they stand for.
PipelineParams
pipelineParams(const MeshOptions& opt)
{
    PipelineParams p = opt.params;
    p.mesh.mode = parseElementMode(opt.mode);
    p.output.dialect = parseInpDialect(opt.dialect);
    p.read.streaming = !opt.noStreaming;
    p.quality.measure = !opt.noQuality;
    for (const auto& s : opt.seeds) p.prepare.seeds.push_back({s[0], s[1], s[2]});
    if (!opt.roi.empty())
        p.prepare.roiIndex = std::array<int, 6>{
            opt.roi[0], opt.roi[1], opt.roi[2], opt.roi[3], opt.roi[4], opt.roi[5]};
    if (!opt.roiMm.empty()) {
        const auto& b = opt.roiMm;
        p.prepare.roiMm = std::array<double, 6>{b[0], b[1], b[2], b[3], b[4], b[5]};
    }
    if (opt.voxelSize.size() == 1)
        p.prepare.voxelSizeMm =
            std::array<double, 3>{opt.voxelSize[0], opt.voxelSize[0], opt.voxelSize[0]};
    if (opt.voxelSize.size() == 3)
        p.prepare.voxelSizeMm =
            std::array<double, 3>{opt.voxelSize[0], opt.voxelSize[1], opt.voxelSize[2]};
    p.fe.axis = {opt.axis[0], opt.axis[1], opt.axis[2]};
    if (!opt.material.empty())
        p.fe.material = std::array<double, 2>{opt.material.at(0), opt.material.at(1)};
    p.fe.bone.calibrationGiven = opt.densityGiven;
    p.fe.bone.densityIntercept = opt.density.at(0);
    p.fe.bone.densitySlope = opt.density.at(1);
    p.fe.bone.modulusCoefficient = opt.modulus.at(0);
    p.fe.bone.modulusExponent = opt.modulus.at(1);
    p.fe.labelMaterials = parseLabelMaterials(opt.labelMaterials);
    p.fe.loadCase = parseDeck(opt.deck);
    p.fe.solver = parseSolver(opt.solver);
    if (!opt.maxMemory.empty()) p.mesh.maxMemoryBytes = parseByteSize(opt.maxMemory);
    return p;
}

// Fail on an unwritable output before the work, not after it.
void
checkOutputs(const MeshOptions& opt)
{
    if (!isMeshFileExtension(opt.output)) {
        throw UsageError(
            opt.output + ": unknown mesh format (" + std::string(kMeshFormatsHint) + ")");
    }
    requireWritable(opt.output);
    if (!opt.report.empty()) requireWritable(opt.report);
    const std::string& grids = opt.params.output.gridsPath;
    if (!grids.empty()) {
        if (!isVdbPath(grids)) throw UsageError("--grids " + grids + ": expected a .vdb file");
        requireWritable(grids);
    }
}

std::string
summaryText(const PipelineResult& r, const std::string& output)
{
    const MeshSizes mesh = r.meshSizes();
    std::ostringstream s;
    s << "read      " << r.inputPath << " (" << r.inputDescription << "): " << r.dims[0] << "x"
      << r.dims[1] << "x" << r.dims[2] << " voxels, spacing " << r.geometry.spacing[0] << " x "
      << r.geometry.spacing[1] << " x " << r.geometry.spacing[2] << " mm\n";
    if (r.prepared) {
        s << "prepared  " << r.preparation.components.size() << " component(s), "
          << r.preparation.removedComponents << " removed, " << r.preparation.cavities.size()
          << " cavit(ies), " << r.preparation.filledCavities << " filled\n";
    }
    s << "made      " << mesh.nodes << " nodes, " << mesh.hexes << " hexes, " << mesh.tets
      << " tets, " << mesh.pyramids << " pyramids, " << mesh.transitionFaces
      << " transition faces, " << r.components.size() << " component(s)\n";
    if (r.quality) s << "quality\n" << qualityTable(*r.quality);
    s << "wrote     " << output << "\n";
    return s.str();
}

// What each stage handled: the scan's voxels until the nodes are numbered, then elements.
void
countStageItems(StageTimer& timer, const PipelineResult& r)
{
    const std::uint64_t voxels = std::uint64_t(r.dims[0]) * r.dims[1] * r.dims[2];
    for (const char* name : {"read", "roi", "resample", "smooth", "labels", "prepare", "morphology",
             "grid", "inside mask", "cell mask", "classify"}) {
        timer.setItems(name, voxels, "voxels");
    }
    const MeshSizes mesh = r.meshSizes();
    timer.setItems("number", mesh.nodes, "nodes");
    for (const char* name : {"emit", "order 2", "fe model", "components", "quality", "write"})
        timer.setItems(name, mesh.elements(), "elements");
}

// --from-report: the recorded job's parameters, input and output. The command line may add
// only what never changes the mesh (threads, memory, what is reported), and the input must be
// the recorded bytes.
PipelineParams
recordedParams(MeshOptions& opt, const PipelineParams& given, const CLI::App& cmd)
{
    const RecordedJob job = readRecordedJob(opt.fromReport);
    for (const CLI::Option* option : cmd.get_options()) {
        if (option->count() == 0) continue;
        for (const auto& path : parametersOfOption(option->get_name())) {
            const ParameterRule* rule = parameterRule(path);
            if (rule && rule->effect == ParameterEffect::MESH)
                throw UsageError(option->get_name() +
                    " cannot be given with --from-report, which reruns the recorded job as it was");
        }
    }
    PipelineParams params = job.params;
    const nlohmann::json values = parameterValues(given);
    nlohmann::json neutral = nlohmann::json::object();
    for (const auto& rule : parameterRules()) {
        const std::string path(rule.path);
        if (rule.effect == ParameterEffect::NEUTRAL) neutral[path] = values.at(path);
    }
    setParameterValues(params, neutral);
    if (opt.input.empty()) opt.input = job.input;
    if (opt.output.empty()) opt.output = job.output;
    checkRecordedInput(job, opt.input, opt.fromReport);
    if (job.version != VDBMESH_VERSION && !opt.quiet)
        std::cerr << "vdbmesh: note: " << opt.fromReport << " was made by vdbmesh " << job.version
                  << ", this is " << VDBMESH_VERSION << ": the mesh may differ\n";
    return params;
}

void
runMesh(MeshOptions& opt, const CLI::App& cmd)
{
    const double startupSeconds = secondsSinceProcessStart(), startupCpu = processCpuSeconds();
    PipelineParams params = pipelineParams(opt);
    if (!opt.fromReport.empty()) params = recordedParams(opt, params, cmd);
    if (opt.input.empty()) throw UsageError("mesh needs an INPUT scan (or --from-report)");
    if (opt.output.empty()) throw UsageError("mesh needs -o OUTPUT (or --from-report)");
    checkOutputs(opt);
    checkParams(params);
    checkOutputParams(opt.output, params);
    params.mesh.idLimit = outputIdLimit(opt.output, params.output.dialect);
    // Beside the output, which needs the room anyway (the system's /tmp may be memory).
    const std::filesystem::path outputFolder = std::filesystem::path(opt.output).parent_path();
    params.mesh.spillDirectory = outputFolder.empty() ? "." : outputFolder.string();
    StageTimer timer(progressWanted(opt.quiet));
    {
        // Loading the program and its libraries, before any stage: part of what a user waits for.
        StageRecord startup;
        startup.name = "startup";
        startup.wallSeconds = startupSeconds;
        startup.cpuSeconds = startupCpu;
        startup.peakRssMb = peakRssMb();
        startup.rssMb = rssMb();
        timer.addFinished(startup);
    }
    Progress progress;
    progress.onStage = [&](Stage stage) { timer.start(stageName(stage)); };
    PipelineResult result;
    try {
        result = meshFile(opt.input, params, progress);
    } catch (const EmptyResultError& e) {
        // The report says what was found and which step removed it; there is no mesh.
        if (!opt.report.empty()) {
            nlohmann::json report = pipelineReport(*e.partial, params, opt.output);
            report["error"] = commandLineMessage(e);
            writeJsonFile(opt.report, report);
        }
        throw;
    }
    if (!result.slabsWhy.empty() && !opt.quiet)
        std::cerr << "vdbmesh: note: " << opt.input << ": " << result.slabsWhy << "\n";
    writeResult(opt.output, result, params, progress);
    timer.stop();

    nlohmann::json report = pipelineReport(result, params, opt.output);
    const std::string summary = summaryText(result, opt.output);
    countStageItems(timer, result);
    // Freeing a big mesh takes measurable time; done here, it is a stage of its own rather
    // than unaccounted time after the report.
    timer.start("release");
    result.mesh = VolumeMesh();
    result.meshParts.reset();
    result.model = FeModel();
    timer.stop();
    nlohmann::json timings = nlohmann::json::object();
    for (const auto& stage : timer.stages()) timings[stage.name] = stage.wallSeconds;
    timings["total"] = timer.total();
    report["timings_s"] = timings;
    report["profile"] = profileJson(timer);
    // The guard's estimate beside what was measured: the memory the run needed beyond what the
    // process held when the mesher started.
    const double estimateMb = double(result.memoryEstimateBytes) / double(1 << 20);
    report["profile"]["memory_estimate_mb"] = estimateMb;
    report["profile"]["grid_mb"] = double(result.gridBytes) / double(1 << 20);
    // Like the thread count, how many slabs never changes a byte: reported with the timings.
    report["profile"]["slabs"] = result.slabs;
    report["profile"]["slab_ghost_cells"] = result.slabGhostCells;
    if (!result.slabsWhy.empty()) report["profile"]["slabs_why"] = result.slabsWhy;
    report["allocator"] = allocatorDescription();
    report["peak_rss_mb"] = peakRssMb();
    if (!opt.report.empty()) writeJsonFile(opt.report, report);

    if (!opt.quiet) {
        std::cout << summary << "time      ";
        for (const auto& stage : timer.stages())
            std::cout << stage.name << " " << stage.wallSeconds << " s, ";
        std::cout << "total " << timer.total() << " s (" << result.threads << " threads)\n";
    }
    if (opt.profile) {
        char line[128];
        std::snprintf(line, sizeof line,
            "          memory estimate %.0f MB beyond what the process held when the mesher "
            "started\n",
            estimateMb);
        std::cout << profileTable(timer) << line;
    }
}

void
addInputOptions(CLI::App* cmd, MeshOptions& opt)
{
    PipelineParams& p = opt.params;
    cmd->add_option("input", opt.input,
        "Scan: .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vdb, or a DICOM directory (required "
        "unless --from-report)");
    cmd->add_option("--from-report", opt.fromReport,
        "Rerun the job a --report recorded: its input (which must have the recorded SHA-256), "
        "parameters and output, unless INPUT or -o are given; only options that never change the "
        "mesh may be added");
    cmd->add_option("--series", p.read.series,
        "DICOM: the series to read, UID or number in `info`'s list (default: the largest)");
    cmd->add_flag("--resample", p.read.resampleSlices,
        "DICOM: interpolate uneven or missing slices onto a uniform grid at the median spacing");
    cmd->add_option("--iso", p.prepare.iso, "Isovalue; corners with value >= iso are inside (HU)")
        ->capture_default_str();
    cmd->add_flag("--largest", p.prepare.keepLargest,
        "Keep only the largest connected component (18-connected)");
    cmd->add_option("--seed", opt.seeds,
           "Keep the components containing this world point X,Y,Z (mm, LPS); repeatable")
        ->delimiter(',')
        ->expected(3)
        ->allow_extra_args(false);
    cmd->add_option("--min-volume", p.prepare.minVolumeMm3,
        "Drop components smaller than this (mm^3); 0 keeps all (default: the island rule, "
        "--island-voxels and --island-fraction)");
    cmd->add_option("--island-voxels", p.prepare.islandVoxels,
           "Island rule: drop components of fewer voxels (unless --min-volume)")
        ->capture_default_str();
    cmd->add_option("--island-fraction", p.prepare.islandFraction,
           "Island rule: drop components under this fraction of the largest one's voxels (unless "
           "--min-volume)")
        ->capture_default_str();
    cmd->add_flag(
        "--fill-cavities", p.prepare.fillCavities, "Fill enclosed cavities (marrow spaces)");
    cmd->add_option("--roi", opt.roi, "Crop to the inclusive index box I0,J0,K0,I1,J1,K1")
        ->delimiter(',')
        ->expected(6);
    cmd->add_option("--roi-mm", opt.roiMm, "Crop to the world box X0,Y0,Z0,X1,Y1,Z1 (mm, LPS)")
        ->delimiter(',')
        ->expected(6);
    cmd->add_option("--voxel-size", opt.voxelSize, "Resample (trilinear) to S or SX,SY,SZ mm")
        ->delimiter(',')
        ->expected(1, 3);
    cmd->add_option("--smooth", p.prepare.smoothSigmaMm, "Gaussian smoothing, sigma in mm");
    cmd->add_option("--hysteresis", p.prepare.hysteresisLow,
        "Also take voxels >= LOW connected to voxels >= iso (hysteresis threshold)");
    cmd->add_option("--close", p.prepare.closeVoxels,
        "Morphological closing, ball radius in voxels (mesh the mask's signed distance)");
    cmd->add_option("--open", p.prepare.openVoxels,
        "Morphological opening, ball radius in voxels (mesh the mask's signed distance)");
    cmd->add_option("--labels", p.prepare.labelsFile,
        "Label map (any image format; resampled onto the scan by physical point)");
    cmd->add_option("--label", p.prepare.labels,
           "Labels to mesh as one body, numbers or names, e.g. 41,42 (default: all nonzero)")
        ->delimiter(',');
    cmd->add_option("--label-names", p.prepare.labelNamesFile,
        "Table of label names, \"NUMBER NAME\" per line");
    cmd->add_flag("--no-streaming", opt.noStreaming,
        "Read the scan whole before meshing instead of slice by slice (same mesh, more "
        "memory)");
}

void
addMesherOptions(CLI::App* cmd, MeshOptions& opt)
{
    PipelineParams& p = opt.params;
    cmd->add_option("-o,--output", opt.output,
        "Mesh file: .inp (ABAQUS/CalculiX), .vtu (VTK), .msh (Gmsh 4.1), or the boundary "
        "surface as .stl / .ply (required unless --from-report)");
    cmd->add_option("--sdf", p.mesh.sdf,
           "Smooth-distortion factor in [0,1]: 1 linear edge points, 0 midpoints")
        ->capture_default_str();
    cmd->add_option("--warp", p.improve.warpAlpha,
           "Merge each lattice point with an edge node closer than this fraction of an edge onto "
           "that node, where that keeps every element valid (0: off; at most 0.5)")
        ->capture_default_str();
    cmd->add_option("--relax", p.improve.relaxPasses,
        "Passes of node relaxation: nodes step away from warning elements wherever every tet stays "
        "valid, boundary nodes at most --relax-shift from where they were (0: off; at most 10; "
        "default " +
            std::to_string(kDefaultRelaxPasses) + ", 0 in voxel mode)");
    cmd->add_option("--relax-shift", p.improve.relaxShift,
           "How far --relax may move a boundary node, in voxels, where its new surface triangles "
           "meet no other part of the surface (0: the boundary stays; at most 0.25)")
        ->capture_default_str();
    cmd->add_option("--mode", opt.mode, "Elements: hex-tet | hex-pyramid-tet | tet | voxel")
        ->capture_default_str();
    cmd->add_option("--order", p.mesh.order,
           "Element order: 1 (C3D8, C3D4, C3D5) or 2 (C3D20R, C3D10, pyramids as collapsed C3D20R)")
        ->capture_default_str();
    cmd->add_option(
           "--dialect", opt.dialect, "For .inp: abaqus | calculix (pyramids as collapsed C3D8)")
        ->capture_default_str();
    cmd->add_option(
           "--threads", p.threads, "Worker threads (0: all cores); never changes the output")
        ->capture_default_str();
    cmd->add_option("--slabs", p.mesh.slabs,
           "Mesh and improve in this many slabs along z, one after another (the same output; the "
           "mesher's and the relaxation's memory is one slab's; 0: whole, or as few slabs as fit "
           "--max-memory when the whole mesh does not; not with voxel mode or --warp)")
        ->capture_default_str();
    cmd->add_option("--report", opt.report, "Write inputs, options, counts and timings as JSON");
    cmd->add_option("--max-memory", opt.maxMemory,
        "Refuse a mesh whose estimated memory exceeds this, whole and in slabs (e.g. 8G; 0: no "
        "limit; default: the memory available)");
    cmd->add_flag("--ras", p.output.ras, "Write coordinates in RAS instead of ITK's LPS");
    cmd->add_flag("--allow-empty", p.mesh.allowEmpty,
        "Exit 0 and write an empty mesh when nothing is inside");
    cmd->add_flag("--compress", p.output.compress,
        "For .vtu: zlib-compress the appended arrays (about 5x smaller on CT meshes, slower to "
        "write)");
    cmd->add_option("--grids", p.output.gridsPath,
        "Also write the grids behind the mesh to this .vdb: scan, inside corners, each cell's case "
        "(for Houdini, vdb_view)");
    cmd->add_flag("--no-quality", opt.noQuality,
        "Skip the quality summary (terminal table and the report's \"quality\"), for batch runs "
        "that do not read it");
    cmd->add_flag("--profile", opt.profile,
        "Print a table of the stages: wall and CPU seconds, items per second, peak memory (also in "
        "--report)");
    cmd->add_flag("-q,--quiet", opt.quiet, "Print nothing on success (but the --profile table)");
}

void
addFeOptions(CLI::App* cmd, MeshOptions& opt)
{
    PipelineParams& p = opt.params;
    cmd->add_option("--axis", opt.axis,
           "Inferior-to-superior world axis X,Y,Z (default 0,0,1: LPS superior)")
        ->delimiter(',')
        ->expected(3)
        ->capture_default_str();
    cmd->add_option("--band", p.fe.bandMm,
           "INFERIOR/SUPERIOR node sets: nodes within this distance (mm) of the ends")
        ->capture_default_str();
    cmd->add_option("--material", opt.material, "One material E,nu (MPa)")
        ->delimiter(',')
        ->expected(2);
    cmd->add_flag("--bone-materials", p.fe.boneMaterials,
        "Materials from HU: density a + b HU, E = c rho^p, binned");
    cmd->add_option("--density", opt.density,
           "HU -> apparent density (g/cm^3): a,b in rho = a + b HU; given, it is the values' own "
           "calibration and they need not be HU")
        ->delimiter(',')
        ->expected(2)
        ->capture_default_str()
        ->each([&opt](const std::string&) { opt.densityGiven = true; });
    cmd->add_option("--modulus", opt.modulus,
           "Density -> E (MPa): c,p in E = c rho^p (Morgan et al. 2003, vertebra)")
        ->delimiter(',')
        ->expected(2)
        ->capture_default_str();
    cmd->add_option("--bins", p.fe.bone.bins, "Number of bone materials")->capture_default_str();
    cmd->add_option("--min-modulus", p.fe.bone.minimumModulus,
           "Bone materials: E (MPa) where the density is <= 0 (soft tissue, noise)")
        ->capture_default_str();
    cmd->add_option("--bone-poisson", p.fe.bone.poissonRatio, "Bone materials: Poisson's ratio")
        ->capture_default_str();
    cmd->add_option(
        "--label-material", opt.labelMaterials, "Material of one label, N=E,nu (repeatable)");
    cmd->add_option("--deck", opt.deck, "Write a runnable load case: compression | torsion");
    cmd->add_flag("--plates", p.fe.plates,
        "Load through rigid end plates (*RIGID BODY) instead of the end nodes themselves");
    cmd->add_option("--displacement", p.fe.displacementMm,
        "Compression: superior end moved this far (mm) towards inferior");
    cmd->add_option("--solver", opt.solver,
           "Deck's *STATIC solver: direct (ccx's default) | iterative (CalculiX: ITERATIVE "
           "CHOLESKY) | iterative-scaling (CalculiX: ITERATIVE SCALING)")
        ->capture_default_str();
    cmd->add_option("--angle", p.fe.angleDeg,
        "Torsion: superior end rotated this far (degrees) about the axis, right hand");
}

}  // namespace

void
addMeshCommand(CLI::App& app)
{
    auto opt = std::make_shared<MeshOptions>();
    CLI::App* cmd = app.add_subcommand("mesh", "Mesh the region value >= iso of a scan");
    addInputOptions(cmd, *opt);
    addMesherOptions(cmd, *opt);
    addFeOptions(cmd, *opt);
    cmd->callback([opt, cmd]() { runMesh(*opt, *cmd); });
}

MeshJob
parseMeshJob(const std::vector<std::string>& arguments)
{
    MeshOptions opt;
    CLI::App cmd("mesh");
    addInputOptions(&cmd, opt);
    addMesherOptions(&cmd, opt);
    addFeOptions(&cmd, opt);
    std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());  // CLI11 pops
    try {
        cmd.parse(reversed);
    } catch (const CLI::ParseError& e) {
        throw UsageError(e.what());
    }
    if (!opt.fromReport.empty()) throw UsageError("--from-report is not a batch job's option");
    return {pipelineParams(opt), opt.input, opt.output};
}

}  // namespace vdbmesh::cli
