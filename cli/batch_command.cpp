#include "batch_command.h"

#include "batch_manifest.h"
#include "child_process.h"
#include "mesh_command.h"
#include "output_files.h"
#include "stage_timer.h"

#include "vdbmesh/pipeline/parameter_record.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/file_hash.h"
#include "vdbmesh/util/memory_guard.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace vdbmesh::cli {

namespace fs = std::filesystem;

namespace {

struct BatchOptions
{
    std::string manifest, summary, shard;
    int jobs = 1;
    int threads = 0;
    bool force = false;
    bool quiet = false;
};

struct JobResult
{
    const BatchJob* job = nullptr;
    std::string status = "pending";  // ok | skipped | failed
    int exitCode = 0;
    double seconds = 0;
    nlohmann::json counts;  // from the job's report (null if unknown)
    std::string error;
    std::string redone;  // why an existing output was made again ("" if it was not there)
    std::string report;  // the job's --report, kept beside the summary ("" if none)
};

// "I/N" -> (I, N), 1 <= I <= N.
std::pair<int, int>
parseShard(const std::string& text)
{
    const auto slash = text.find('/');
    int i = 0, n = 0;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("");
        std::size_t used = 0;
        i = std::stoi(text.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("");
        n = std::stoi(text.substr(slash + 1), &used);
        if (used != text.size() - slash - 1) throw std::invalid_argument("");
    } catch (const std::logic_error&) {
        throw UsageError("--shard " + text + ": expected I/N, e.g. 2/8");
    }
    if (n < 1 || i < 1 || i > n) throw UsageError("--shard " + text + ": expected 1 <= I <= N");
    return {i, n};
}

std::string
defaultSummaryPath(const std::string& manifest, const std::pair<int, int>& shard)
{
    fs::path p(manifest);
    std::string stem = (p.parent_path() / p.stem()).string();
    if (shard.second > 1)
        stem += ".shard-" + std::to_string(shard.first) + "-of-" + std::to_string(shard.second);
    return stem + ".summary.json";
}

// "m.summary.json" -> "m.reports": where the jobs' reports are kept.
std::string
reportsFolderOf(const std::string& summaryPath)
{
    std::string stem = summaryPath.substr(0, summaryPath.rfind('.'));
    const std::string suffix = ".summary";
    if (stem.size() > suffix.size() &&
        stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
        stem.resize(stem.size() - suffix.size());
    return stem + ".reports";
}

// A temporary folder for the jobs' reports and error streams, removed with the object.
class ScratchDir
{
public:
    ScratchDir()
    {
        std::string pattern = (fs::temp_directory_path() / "vdbmesh-batch-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw OutputError(pattern + ": cannot create a temporary folder");
        mPath = pattern;
    }
    ~ScratchDir()
    {
        std::error_code ec;
        fs::remove_all(mPath, ec);
    }
    std::string file(const std::string& name) const { return (mPath / name).string(); }

private:
    fs::path mPath;
};

std::string
readWhole(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The job's one-line error as the job printed it: its own "vdbmesh: " line (after any library
// warnings), else the first line it wrote (a parse error's, before CLI11's "Run with --help"
// hint), without the program's prefix.
std::string
firstErrorLine(const std::string& path, int exitCode)
{
    std::istringstream lines(readWhole(path));
    std::string line, first, own;
    while (std::getline(lines, line) && own.empty()) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (line.rfind("vdbmesh: ", 0) == 0) own = line.substr(9);
        if (first.empty()) first = line;
    }
    std::string error = own.empty() ? first : own;
    if (error.empty())
        error = exitCode >= 128 ? "killed by signal " + std::to_string(exitCode - 128)
                                : "failed without a message";
    return error + " (exit " + std::to_string(exitCode) + ")";
}

nlohmann::json
countsOfReport(const std::string& path)
{
    try {
        const auto report = nlohmann::json::parse(readWhole(path));
        const auto& c = report.at("counts");
        return {{"nodes", c.at("nodes")}, {"elements", c.at("elements")}, {"hexes", c.at("hexes")},
            {"tets", c.at("tets")}, {"pyramids", c.at("pyramids")}};
    } catch (const nlohmann::json::exception&) {
        return nullptr;
    }
}

// Counts of outputs a previous run of the same summary recorded, to carry over to skipped jobs.
std::map<std::string, nlohmann::json>
previousCounts(const std::string& summaryPath)
{
    std::map<std::string, nlohmann::json> out;
    try {
        const auto summary = nlohmann::json::parse(readWhole(summaryPath));
        for (const auto& row : summary.at("results")) {
            if (!row.at("counts").is_null())
                out[row.at("output").get<std::string>()] = row.at("counts");
        }
    } catch (const nlohmann::json::exception&) {
        // none, or not ours: skipped jobs then have no counts
    }
    return out;
}

std::string
csvField(const std::string& s)
{
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

nlohmann::json
resultJson(const JobResult& r)
{
    return {{"job", r.job->number}, {"input", r.job->input}, {"output", r.job->output},
        {"status", r.status}, {"exit_code", r.exitCode}, {"seconds", r.seconds},
        {"counts", r.counts},
        {"error", r.error.empty() ? nlohmann::json() : nlohmann::json(r.error)},
        {"redone", r.redone.empty() ? nlohmann::json() : nlohmann::json(r.redone)},
        {"report", r.report.empty() ? nlohmann::json() : nlohmann::json(r.report)}};
}

std::string
summaryCsv(const std::vector<JobResult>& results)
{
    std::string text = "job,input,output,status,exit_code,seconds,nodes,elements,error,redone\n";
    for (const auto& r : results) {
        auto count = [&](const char* k) {
            return r.counts.is_null() ? std::string() : r.counts[k].dump();
        };
        text += std::to_string(r.job->number) + "," + csvField(r.job->input) + "," +
            csvField(r.job->output) + "," + r.status + "," + std::to_string(r.exitCode) + "," +
            std::to_string(r.seconds) + "," + count("nodes") + "," + count("elements") + "," +
            csvField(r.error) + "," + csvField(r.redone) + "\n";
    }
    return text;
}

// The command line of one job: the job's own options last, so that they win; its share of the
// memory unless it says its own.
std::vector<std::string>
jobArguments(
    const BatchJob& job, int threads, const std::string& memoryShare, const ScratchDir& scratch)
{
    std::vector<std::string> args = {"mesh", job.input, "-o", job.output, "--threads",
        std::to_string(threads), "--quiet", "--report",
        scratch.file(std::to_string(job.number) + ".json")};
    bool ownMemory = false;
    for (const auto& o : job.options) ownMemory = ownMemory || o.rfind("--max-memory", 0) == 0;
    if (!ownMemory) args.insert(args.end(), {"--max-memory", memoryShare});
    args.insert(args.end(), job.options.begin(), job.options.end());
    return args;
}

// Why the existing output of `job` is not the one its command line `args` makes now, or ""
// when it records the same job: the same input bytes, parameters and tool version.
std::string
whyNotThisJob(const BatchJob& job, const std::vector<std::string>& args)
{
    const std::string recorded = recordedJobDigest(job.output);
    if (recorded.empty()) return "the existing output records no job digest";
    MeshJob parsed;
    try {
        parsed = parseMeshJob({args.begin() + 1, args.end()});
        const std::string digest =
            jobDigest(sha256File(parsed.input), meshParameterRecord(parsed.params));
        if (digest == recorded) return "";
    } catch (const std::exception&) {
        return "its options or input no longer make a job";  // the run says what is wrong
    }
    return "its input, options or the tool's version changed since the output was made";
}

// Outputs are renamed into place when complete, so one that exists is whole: it is skipped
// when it records this job (its digest), with the counts a previous summary recorded;
// otherwise r.redone says why it is made again.
bool
skipIfDone(JobResult& r, const std::vector<std::string>& args,
    const std::map<std::string, nlohmann::json>& carried)
{
    if (!fs::is_regular_file(r.job->output)) return false;
    r.redone = whyNotThisJob(*r.job, args);
    if (!r.redone.empty()) return false;
    r.status = "skipped";
    const auto c = carried.find(r.job->output);
    if (c != carried.end()) r.counts = c->second;
    return true;
}

// One line per job: its status, output, time and element count, or its error.
void
printResults(const std::vector<JobResult>& results)
{
    for (const auto& r : results) {
        std::cout << "job " << r.job->number << "  " << r.status << "  " << r.job->output;
        if (r.status == "ok")
            std::cout << "  " << r.seconds << " s, "
                      << (r.counts.is_null() ? std::string("?") : r.counts["elements"].dump())
                      << " elements";
        if (!r.error.empty()) std::cout << "  " << r.error;
        if (!r.redone.empty()) std::cout << "  (redone: " << r.redone << ")";
        std::cout << "\n";
    }
}

void
runBatch(const BatchOptions& opt)
{
    if (opt.jobs < 1) throw UsageError("--jobs must be >= 1");
    if (opt.threads < 0) throw UsageError("--threads must be >= 1 (0: all cores)");
    const auto shard = opt.shard.empty() ? std::pair<int, int>{1, 1} : parseShard(opt.shard);
    const std::vector<BatchJob> all = readManifest(opt.manifest);
    const std::string summaryPath =
        opt.summary.empty() ? defaultSummaryPath(opt.manifest, shard) : opt.summary;
    requireWritable(summaryPath);
    const auto carried = previousCounts(summaryPath);
    const std::string reportsFolder = reportsFolderOf(summaryPath);
    std::error_code ec;

    std::vector<JobResult> results;
    for (const auto& job : all) {
        if (int((job.number - 1) % std::size_t(shard.second)) == shard.first - 1) {
            JobResult r;
            r.job = &job;
            results.push_back(r);
        }
    }
    const int budget = opt.threads > 0 ? opt.threads : tbb::info::default_concurrency();
    const int perJob = std::max(1, budget / opt.jobs);
    // Concurrent jobs share the memory: each may use its part (unless its options say).
    const std::string memoryShare = std::to_string(availableMemoryBytes() / std::size_t(opt.jobs));

    ScratchDir scratch;
    const bool progress = progressWanted(opt.quiet);
    std::map<pid_t, std::size_t> running;
    std::map<std::size_t, std::chrono::steady_clock::time_point> started;
    std::size_t next = 0, done = 0, failed = 0;
    const auto begin = std::chrono::steady_clock::now();
    auto showProgress = [&] {
        if (progress) {
            std::fprintf(stderr, "\r\033[Kbatch: %zu of %zu done, %zu failed, %zu running", done,
                results.size(), failed, running.size());
        }
    };
    while (next < results.size() || !running.empty()) {
        while (next < results.size() && int(running.size()) < opt.jobs) {
            const std::size_t k = next++;
            JobResult& r = results[k];
            const BatchJob& job = *r.job;
            const auto args = jobArguments(job, perJob, memoryShare, scratch);
            if (!opt.force && skipIfDone(r, args, carried)) {
                ++done;
                continue;
            }
            const fs::path folder = fs::path(job.output).parent_path();
            if (!folder.empty()) fs::create_directories(folder, ec);
            running[startSelf(args, scratch.file(std::to_string(job.number) + ".err"))] = k;
            started[k] = std::chrono::steady_clock::now();
        }
        showProgress();
        int exitCode = 0;
        const pid_t pid = waitForChild(exitCode);
        if (pid < 0) break;
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        const std::size_t k = it->second;
        running.erase(it);
        JobResult& r = results[k];
        r.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started[k]).count();
        r.exitCode = exitCode;
        r.status = exitCode == 0 ? "ok" : "failed";
        if (exitCode == 0) {
            const std::string report = scratch.file(std::to_string(r.job->number) + ".json");
            r.counts = countsOfReport(report);
            // Kept beside the summary: what `mesh --from-report` reruns the job from.
            r.report = reportsFolder + "/" + std::to_string(r.job->number) + ".json";
            fs::create_directories(reportsFolder, ec);
            writeTextFile(r.report, readWhole(report));
        } else {
            r.error =
                firstErrorLine(scratch.file(std::to_string(r.job->number) + ".err"), exitCode);
            ++failed;
        }
        ++done;
    }
    if (progress) std::fprintf(stderr, "\r\033[K");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

    std::size_t ok = 0, skipped = 0;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results) {
        ok += r.status == "ok";
        skipped += r.status == "skipped";
        rows.push_back(resultJson(r));
    }
    if (summaryPath.size() >= 4 && summaryPath.compare(summaryPath.size() - 4, 4, ".csv") == 0) {
        writeTextFile(summaryPath, summaryCsv(results));
    } else {
        writeJsonFile(summaryPath,
            {{"tool", "vdbmesh"}, {"version", VDBMESH_VERSION}, {"manifest", opt.manifest},
                {"shard", std::to_string(shard.first) + "/" + std::to_string(shard.second)},
                {"jobs_in_manifest", all.size()}, {"concurrent_jobs", opt.jobs},
                {"threads_per_job", perJob}, {"ok", ok}, {"skipped", skipped}, {"failed", failed},
                {"seconds", seconds}, {"results", rows}});
    }
    if (!opt.quiet) {
        printResults(results);
        std::cout << "batch     " << results.size() << " jobs: " << ok << " ok, " << skipped
                  << " skipped (complete), " << failed << " failed in " << seconds << " s ("
                  << opt.jobs << " at a time, " << perJob << " threads each); summary "
                  << summaryPath << "\n";
    }
    if (failed) {
        const JobResult* first = nullptr;
        for (const auto& r : results) {
            if (!first && r.status == "failed") first = &r;
        }
        throw JobsFailedError(std::to_string(failed) + " of " + std::to_string(results.size()) +
            " jobs failed, the first (job " + std::to_string(first->job->number) +
            "): " + first->error + "; summary " + summaryPath);
    }
}

}  // namespace

void
addBatchCommand(CLI::App& app)
{
    auto opt = std::make_shared<BatchOptions>();
    CLI::App* cmd = app.add_subcommand(
        "batch", "Run the mesh jobs of a manifest (CSV or JSON), several at a time");
    cmd->add_option("manifest", opt->manifest,
           "CSV with a header row input,output[,options], or JSON [{input, output, options}]")
        ->required();
    cmd->add_option("--jobs", opt->jobs, "Jobs at a time, each in its own process")
        ->capture_default_str();
    cmd->add_option("--threads", opt->threads,
           "Threads for all jobs together (0: all cores); each job gets threads / jobs")
        ->capture_default_str();
    cmd->add_option("--shard", opt->shard,
        "Run only the jobs I, I+N, I+2N, ... (1-based), e.g. a cluster array task's I/N");
    cmd->add_option("--summary", opt->summary,
        "Summary file, .json or .csv (default: MANIFEST's name with .summary.json)");
    cmd->add_flag("--force", opt->force, "Redo jobs whose output already exists");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
    cmd->callback([opt]() { runBatch(*opt); });
}

}  // namespace vdbmesh::cli
