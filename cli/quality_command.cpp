#include "quality_command.h"

#include "output_files.h"

#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/readback/vtu_mesh.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

struct QualityOptions
{
    std::string mesh, report;
    bool quiet = false;
};

bool
endsWith(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() &&
        s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void
runQuality(const QualityOptions& opt)
{
    if (!opt.report.empty()) requireWritable(opt.report);
    CornerMesh mesh;
    std::uint64_t skipped = 0;
    if (endsWith(opt.mesh, ".inp")) {
        mesh = cornerMeshOf(readInpDeck(opt.mesh));
    } else if (endsWith(opt.mesh, ".vtu")) {
        mesh = readVtuCorners(opt.mesh, &skipped);
    } else {
        throw UsageError(opt.mesh + ": quality reads .inp or .vtu");
    }
    if (mesh.shapes.empty()) throw InputError(opt.mesh + ": no solid elements");
    const MeshQuality q = measureMeshQuality(mesh);
    if (!opt.report.empty()) {
        writeJsonFile(opt.report,
            {{"mesh", opt.mesh}, {"quality", qualityJson(q)}, {"skipped_cells", skipped}});
    }
    if (!opt.quiet) {
        std::cout << opt.mesh << "\n" << qualityTable(q);
        if (skipped) std::cout << skipped << " cells of other types skipped\n";
    }
    if (q.errors)
        throw BadElementsError(opt.mesh + ": " + std::to_string(q.errors) +
            " error elements (volume or Jacobian <= 0)");
}

}  // namespace

void
addQualityCommand(CLI::App& app)
{
    auto opt = std::make_shared<QualityOptions>();
    CLI::App* cmd = app.add_subcommand(
        "quality", "Element quality of a mesh (.inp or .vtu): measures, errors, warnings");
    cmd->add_option("mesh", opt->mesh, "The mesh")->required()->check(CLI::ExistingFile);
    cmd->add_option("--report", opt->report, "Write the summary, histograms and criteria as JSON");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing (the exit status still tells)");
    cmd->callback([opt]() { runQuality(*opt); });
}

}  // namespace vdbmesh::cli
