#include "sweep_command.h"

#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/atomic_file.h"
#include "vdbmesh/corner_warp.h"
#include "vdbmesh/errors.h"
#include "vdbmesh/load_scan.h"
#include "vdbmesh/sdf_sweep.h"

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

struct SweepOptions
{
    std::string input, csv, plot, sdf = "0:1:0.1", mode = "hex-tet", title;
    double iso = 200.0, warp = 0.0;
    int relax = kRelaxNotGiven;
    double relaxShift = kDefaultRelaxShift;
    int threads = 0;
    bool paper = false, quiet = false;
};

void
runSweep(const SweepOptions& opt)
{
    const std::vector<double> sdfs = parseSdfList(opt.sdf);
    MeshParams params;
    params.iso = opt.iso;
    params.mode = parseElementMode(opt.mode);
    params.warpAlpha = opt.warp;
    params.relaxPasses = opt.relax == kRelaxNotGiven ? defaultRelaxPasses(params.mode) : opt.relax;   // meshScan checks both ranges
    params.relaxShift = opt.relaxShift;
    if (!(opt.warp >= 0 && opt.warp <= kMaxWarpAlpha)) throw UsageError("--warp must be in [0, 0.5]");
    if (!opt.csv.empty()) requireWritable(opt.csv);
    if (!opt.plot.empty()) requireWritable(opt.plot);
    const int threads = opt.threads > 0 ? opt.threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    StageTimer timer(progressWanted(opt.quiet));
    timer.start("read");
    std::string what;
    const Scan scan = loadScan(opt.input, LoadOptions{}, &what);
    timer.start("sweep (" + std::to_string(sdfs.size() + 1) + " meshes)");
    const std::vector<SweepRow> rows = sweepSdf(scan, params, sdfs);
    timer.stop();
    const std::string csv = sweepCsv(rows);
    if (!opt.csv.empty()) writeTextFile(opt.csv, csv);
    if (!opt.plot.empty()) {
        const std::string title = opt.title.empty() ? opt.input + ", iso " + CLI::detail::to_string(opt.iso) + ", " + opt.mode : opt.title;
        writeTextFile(opt.plot, sweepSvg(rows, title, opt.paper));
    }
    if (!opt.quiet) {
        std::printf("%s (%s), iso %g, %s\n%5s %10s %8s %10s %8s %10s %10s %12s %10s %10s\n", opt.input.c_str(), what.c_str(), opt.iso,
            opt.mode.c_str(), "SDF", "elements", "errors", "warnings", "warn %", "cut warn %", "strict %", "volume mm3", "mean shift", "max shift");
        for (const auto& r : rows) {
            std::printf("%5.2f %10llu %8llu %10llu %8.3f %10.3f %10.3f %12.6g %10.4f %10.4f\n", r.sdf,
                static_cast<unsigned long long>(r.elements), static_cast<unsigned long long>(r.errors),
                static_cast<unsigned long long>(r.warnings), r.elements ? 100.0 * double(r.warnings) / double(r.elements) : 0.0,
                r.cutCellElements ? 100.0 * double(r.cutCellWarnings) / double(r.cutCellElements) : 0.0,
                r.elements ? 100.0 * double(r.strictWarnings) / double(r.elements) : 0.0, r.volume, r.meanShift, r.maxShift);
        }
    }
}

}  // namespace

void
addSweepCommand(CLI::App& app)
{
    auto opt = std::make_shared<SweepOptions>();
    CLI::App* cmd = app.add_subcommand("sweep", "Quality and smoothness against the SDF (the paper's Table 3) for a scan");
    cmd->add_option("input", opt->input, "Scan (any format mesh reads)")->required();
    cmd->add_option("--iso", opt->iso, "Isovalue")->capture_default_str();
    cmd->add_option("--sdf", opt->sdf, "SDF values: a:b:step or a,b,c")->capture_default_str();
    cmd->add_option("--mode", opt->mode, "Elements: hex-tet | hex-pyramid-tet | tet | voxel")->capture_default_str();
    cmd->add_option("--warp", opt->warp, "Corner warp distance as a fraction of an edge (0: off), as mesh --warp")->capture_default_str();
    cmd->add_option("--relax", opt->relax, "Passes of node relaxation (0: off; default 3, 0 in voxel mode), as mesh --relax");
    cmd->add_option("--relax-shift", opt->relaxShift, "Largest boundary-node move of --relax, in voxels, as mesh --relax-shift")->capture_default_str();
    cmd->add_option("-o,--csv", opt->csv, "Write the table as CSV");
    cmd->add_option("--plot", opt->plot, "Write an SVG plot of warnings and boundary shift against the SDF");
    cmd->add_option("--title", opt->title, "The plot's title");
    cmd->add_flag("--paper", opt->paper, "Draw the paper's Table 3 warnings in the plot");
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
    cmd->callback([opt]() { runSweep(*opt); });
}

}  // namespace vdbmesh::cli
