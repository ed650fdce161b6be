#include "sweep_command.h"

#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/sdf_sweep.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/vdbmesh.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

// The preparation and mesher options `mesh` has, with its defaults (PipelineParams).
struct SweepOptions
{
    PipelineParams params;
    std::string input, csv, plot, sdf = kDefaultSweepSdfs, title;
    std::string mode = elementModeName(PipelineParams{}.mesh.mode);
    bool paper = false, quiet = false;
};

void
printTable(const SweepOptions& opt, const std::string& what, const std::vector<SweepRow>& rows)
{
    std::printf("%s (%s), iso %g, %s\n%5s %10s %8s %10s %8s %10s %10s %12s %10s %10s\n",
        opt.input.c_str(), what.c_str(), opt.params.prepare.iso, opt.mode.c_str(), "SDF",
        "elements", "errors", "warnings", "warn %", "cut warn %", "strict %", "volume mm3",
        "mean shift", "max shift");
    for (const auto& r : rows) {
        std::printf("%5.2f %10llu %8llu %10llu %8.3f %10.3f %10.3f %12.6g %10.4f %10.4f\n", r.sdf,
            static_cast<unsigned long long>(r.elements), static_cast<unsigned long long>(r.errors),
            static_cast<unsigned long long>(r.warnings),
            r.elements ? 100.0 * double(r.warnings) / double(r.elements) : 0.0,
            r.cutCellElements ? 100.0 * double(r.cutCellWarnings) / double(r.cutCellElements) : 0.0,
            r.elements ? 100.0 * double(r.strictWarnings) / double(r.elements) : 0.0, r.volume,
            r.meanShift, r.maxShift);
    }
}

void
runSweep(const SweepOptions& opt)
{
    const std::vector<double> sdfs = parseSdfList(opt.sdf);
    PipelineParams params = opt.params;
    params.mesh.mode = parseElementMode(opt.mode);
    // The sweep reads no quality summary of its own and writes no mesh.
    params.quality.measure = false;
    checkParams(params);
    if (!opt.csv.empty()) requireWritable(opt.csv);
    if (!opt.plot.empty()) requireWritable(opt.plot);
    StageTimer timer(progressWanted(opt.quiet));
    // Reading and preparing as stages of their own; the meshes, one per SDF, as one stage.
    const std::string sweepStage = "sweep (" + std::to_string(sdfs.size() + 1) + " meshes)";
    Progress progress;
    progress.onStage = [&](Stage stage) {
        if (stage < Stage::INSIDE_MASK) {
            timer.start(stageName(stage));
        } else if (timer.stages().empty() || timer.stages().back().name != sweepStage) {
            timer.start(sweepStage);
        }
    };
    std::string what;
    const std::vector<SweepRow> rows = sweepFile(opt.input, params, sdfs, progress, &what);
    timer.stop();
    const std::string csv = sweepCsv(rows);
    if (!opt.csv.empty()) writeTextFile(opt.csv, csv);
    if (!opt.plot.empty()) {
        const std::string title = opt.title.empty()
            ? opt.input + ", iso " + CLI::detail::to_string(params.prepare.iso) + ", " + opt.mode
            : opt.title;
        writeTextFile(opt.plot, sweepSvg(rows, title, opt.paper));
    }
    if (!opt.quiet) printTable(opt, what, rows);
}

}  // namespace

void
addSweepCommand(CLI::App& app)
{
    auto opt = std::make_shared<SweepOptions>();
    PipelineParams& p = opt->params;
    CLI::App* cmd = app.add_subcommand(
        "sweep", "Quality and smoothness against the SDF (the paper's Table 3) for a scan");
    cmd->add_option("input", opt->input,
           "Scan (any format mesh reads), read and prepared as mesh prepares it")
        ->required();
    cmd->add_option("--iso", p.prepare.iso, "Isovalue")->capture_default_str();
    cmd->add_option("--min-volume", p.prepare.minVolumeMm3,
        "Drop components smaller than this (mm^3) before meshing, as mesh --min-volume; 0 keeps "
        "all (default: mesh's island rule)");
    cmd->add_flag("--largest", p.prepare.keepLargest,
        "Keep only the largest connected component, as mesh --largest");
    cmd->add_flag("--fill-cavities", p.prepare.fillCavities,
        "Fill enclosed cavities, as mesh --fill-cavities");
    cmd->add_option("--sdf", opt->sdf, "SDF values: a:b:step or a,b,c")->capture_default_str();
    cmd->add_option("--mode", opt->mode, "Elements: hex-tet | hex-pyramid-tet | tet | voxel")
        ->capture_default_str();
    cmd->add_option("--warp", p.improve.warpAlpha,
           "Corner warp distance as a fraction of an edge (0: off), as mesh --warp")
        ->capture_default_str();
    cmd->add_option("--relax", p.improve.relaxPasses,
        "Passes of node relaxation (0: off; default " + std::to_string(kDefaultRelaxPasses) +
            ", 0 in voxel mode), as mesh --relax");
    cmd->add_option("--relax-shift", p.improve.relaxShift,
           "Largest boundary-node move of --relax, in voxels, as mesh --relax-shift")
        ->capture_default_str();
    cmd->add_option("-o,--csv", opt->csv, "Write the table as CSV");
    cmd->add_option(
        "--plot", opt->plot, "Write an SVG plot of warnings and boundary shift against the SDF");
    cmd->add_option("--title", opt->title, "The plot's title");
    cmd->add_flag("--paper", opt->paper, "Draw the paper's Table 3 warnings in the plot");
    cmd->add_option("--threads", p.threads, "Worker threads (0: all cores)");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
    cmd->callback([opt]() { runSweep(*opt); });
}

}  // namespace vdbmesh::cli
