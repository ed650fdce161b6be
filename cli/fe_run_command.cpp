#include "fe_run_command.h"

#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/readback/load_case_result.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/write_results.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

struct FeRunOptions
{
    std::string deck, output, report, ccx = "ccx";
    int threads = 0;
    bool quiet = false;
};

// Runs `ccx -i job` in `dir` with its output in `log`; returns the exit status.
int
runSolver(const std::string& ccx, const std::filesystem::path& dir, const std::string& job,
    const std::string& log, int threads)
{
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start " + ccx);
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || chdir(dir.c_str()) != 0) _exit(126);
        dup2(fd, 1);
        dup2(fd, 2);
        if (threads > 0) setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
        execlp(ccx.c_str(), ccx.c_str(), "-i", job.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error("lost the solver process");
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The first line of the log that CalculiX marks as an error, for the one-line message.
std::string
firstErrorLine(const std::string& log)
{
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find("*ERROR") != std::string::npos) return line.substr(line.find("*ERROR"));
    }
    return "";
}

int
runFeRun(const FeRunOptions& opt)
{
    const std::filesystem::path deckPath(opt.deck);
    if (deckPath.extension() != ".inp") throw UsageError(opt.deck + ": fe-run needs an .inp deck");
    const std::string vtu = opt.output.empty()
        ? (deckPath.parent_path() / (deckPath.stem().string() + "_results.vtu")).string()
        : opt.output;
    if (std::filesystem::path(vtu).extension() != ".vtu")
        throw UsageError(vtu + ": results are written as .vtu");
    StageTimer timer(progressWanted(opt.quiet));
    timer.start("read deck");
    const InpDeck deck = readInpDeck(opt.deck);
    if (deck.load.loadCase.empty())
        throw InputError(
            opt.deck + ": no \"** vdbmesh load:\" line; write the deck with mesh --deck");
    requireWritable(vtu);
    if (!opt.report.empty()) requireWritable(opt.report);

    timer.start("solve (ccx)");
    const std::filesystem::path dir =
        deckPath.parent_path().empty() ? std::filesystem::path(".") : deckPath.parent_path();
    const std::string job = deckPath.stem().string();
    const std::string log = (dir / (job + ".ccx.log")).string();
    const std::string dat = (dir / (job + ".dat")).string(), frd = (dir / (job + ".frd")).string();
    std::filesystem::remove(dat);
    std::filesystem::remove(frd);  // never read an earlier run's results
    const int status = runSolver(opt.ccx, dir, job, log, opt.threads);
    if (status == 127)
        throw UsageError(opt.ccx + ": not found (install calculix-ccx, or give --ccx PATH)");
    const std::string error = firstErrorLine(log);
    if (status != 0 || !error.empty()) {
        throw InputError(opt.deck + ": ccx failed (exit " + std::to_string(status) + ")" +
            (error.empty() ? "" : ": " + error) + "; see " + log);
    }

    timer.start("results");
    const CcxDat printed = readCcxDat(dat);
    const LoadCaseResult result = loadCaseResult(deck, printed, dat);
    writeResultsVtu(vtu, deck, readFrdNodalResults(frd));
    timer.stop();

    const bool torsion = result.loadCase == "torsion";
    if (!opt.report.empty()) {
        nlohmann::json report = {{"deck", opt.deck}, {"load_case", result.loadCase},
            {"applied", result.applied}, {"applied_unit", torsion ? "rad" : "mm"},
            {"axial_force_N", result.force}, {"torque_Nmm", result.torque},
            {"stiffness", result.stiffness}, {"stiffness_unit", torsion ? "N mm/rad" : "N/mm"},
            {"reaction_nodes", result.nodes}, {"results", vtu}, {"log", log}};
        writeJsonFile(opt.report, report);
    }
    if (!opt.quiet) {
        std::cout << "solved    " << opt.deck << " (" << deck.nodeCount() << " nodes, "
                  << deck.elementCount() << " elements)\n";
        if (torsion) {
            std::cout << "torque    " << result.torque << " N mm at " << result.applied
                      << " rad; stiffness " << result.stiffness << " N mm/rad\n";
        } else {
            std::cout << "force     " << result.force << " N at " << result.applied
                      << " mm; stiffness " << result.stiffness << " N/mm\n";
        }
        std::cout << "wrote     " << vtu << "\n";
    }
    return 0;
}

}  // namespace

void
addFeRunCommand(CLI::App& app)
{
    auto opt = std::make_shared<FeRunOptions>();
    CLI::App* cmd = app.add_subcommand("fe-run",
        "Solve a deck written by mesh --deck with CalculiX; print reaction and stiffness");
    cmd->add_option("deck", opt->deck, "The .inp deck (CalculiX dialect)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option(
        "-o,--output", opt->output, "Results as .vtu (default: DECK_results.vtu beside the deck)");
    cmd->add_option("--report", opt->report, "Write the load, reaction and stiffness as JSON");
    cmd->add_option("--ccx", opt->ccx, "The CalculiX executable")->capture_default_str();
    cmd->add_option(
        "--threads", opt->threads, "Solver threads (OMP_NUM_THREADS; 0: ccx's default)");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
    cmd->callback([opt]() { runFeRun(*opt); });
}

}  // namespace vdbmesh::cli
