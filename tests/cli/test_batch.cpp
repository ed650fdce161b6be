// `vdbmesh batch` end to end: a manifest of 20 jobs with one corrupt scan, a batch killed
// midway and rerun, and a manifest split into shards, all compared byte for byte with one
// uninterrupted run.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

constexpr int kJobs = 20;
constexpr int kCorruptJob = 11;

// 19 sphere phantoms of different radii and a corrupt scan (job 11), and a manifest writing
// into `outputs` (.inp and .vtu, options varying by job).
std::string
writeInputsAndManifest(const TempDir& dir, const std::string& manifest, const std::string& outputs)
{
    const std::string cli = cliPath();
    std::ofstream m(dir.file(manifest));
    m << "input,output,options\n# one job a line; options are mesh options\n";
    std::string make;
    for (int j = 1; j <= kJobs; ++j) {
        if (j == kCorruptJob) {
            m << "bad.nii.gz," << outputs << "/bad.inp,--iso 150\n";
            continue;
        }
        const std::string in = "s" + std::to_string(j) + ".nii.gz";
        if (!fs::exists(dir.file(in))) {
            make += (make.empty() ? "" : " && ") + cli +
                " phantom sphere --dims 28,28,28 -q --radius " + std::to_string(4 + j % 8) +
                " -o " + in;
        }
        m << in << "," << outputs << "/s" << j << (j % 2 ? ".inp" : ".vtu") << ",\"--iso 150 --sdf "
          << (j % 3) * 0.5 << "\"\n";
    }
    std::ofstream(dir.file("bad.nii.gz")) << std::string(348, '\x5c') << "not a scan";
    return make;
}

std::map<std::string, std::string>
filesUnder(const fs::path& folder)
{
    std::map<std::string, std::string> out;
    if (!fs::exists(folder)) return out;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string name = e.path().filename().string();
        if (name[0] != '.')
            out[name] = readBytes(e.path().string());  // not a job's unfinished temporary
    }
    return out;
}

nlohmann::json
readJson(const std::string& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

class Batch : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        dir = new TempDir;
        const std::string make = writeInputsAndManifest(*dir, "all.csv", "reference");
        const auto made = runCommand(make, dir->path().string());
        ASSERT_EQ(made.exitCode, 0) << made.err;
        full = new CommandResult(
            runCommand(cliPath() + " batch all.csv --jobs 2 --threads 2", dir->path().string()));
        reference = new std::map<std::string, std::string>(filesUnder(dir->path() / "reference"));
    }
    static void TearDownTestSuite()
    {
        delete reference;
        delete full;
        delete dir;
    }
    static TempDir* dir;
    static CommandResult* full;
    static std::map<std::string, std::string>* reference;
};
TempDir* Batch::dir = nullptr;
CommandResult* Batch::full = nullptr;
std::map<std::string, std::string>* Batch::reference = nullptr;

TEST_F(Batch, OneCorruptScanFailsItsJobOnly)
{
    EXPECT_EQ(full->exitCode, 8) << "exit 8: some jobs failed\n" << full->err;
    EXPECT_EQ(reference->size(), std::size_t(kJobs - 1));
    EXPECT_FALSE(reference->count("bad.inp"));
    EXPECT_NE(full->err.find("bad.nii.gz"), std::string::npos) << full->err;
    for (const auto& [name, bytes] : *reference) EXPECT_FALSE(bytes.empty()) << name;
    const auto summary = readJson(dir->file("all.summary.json"));
    EXPECT_EQ(summary["ok"].get<int>(), kJobs - 1);
    EXPECT_EQ(summary["failed"].get<int>(), 1);
    ASSERT_EQ(summary["results"].size(), std::size_t(kJobs));
    for (const auto& row : summary["results"]) {
        const bool bad = row["job"].get<int>() == kCorruptJob;
        EXPECT_EQ(row["status"].get<std::string>(), bad ? "failed" : "ok") << row.dump();
        if (bad) {
            EXPECT_EQ(row["exit_code"].get<int>(), 3) << "an input error";
            EXPECT_NE(row["error"].get<std::string>().find("bad.nii.gz"), std::string::npos)
                << row.dump();
        } else {
            EXPECT_GT(row["counts"]["elements"].get<int>(), 0) << row.dump();
        }
    }
    // The outputs are the meshes `mesh` writes for the same input and options.
    const auto one =
        runCommand(cliPath() + " mesh s4.nii.gz -o one.vtu --iso 150 --sdf 0.5 -q --threads 1",
            dir->path().string());
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_EQ(readBytes(dir->file("one.vtu")), reference->at("s4.vtu"));
}

TEST_F(Batch, AKilledBatchRerunDoesOnlyTheRestAndMatchesAnUninterruptedRun)
{
    writeInputsAndManifest(*dir, "killed.csv", "killed");
    // One job at a time; SIGKILL (no handler runs) once some outputs exist.
    const auto killed = runCommand(cliPath() +
            " batch killed.csv --jobs 1 --threads 1 -q & pid=$!; "
            "n=0; while [ \"$(ls killed 2>/dev/null | grep -c '^s')\" -lt 5 ] && [ $n -lt 3000 ]; "
            "do sleep 0.02; n=$((n+1)); done; "
            "kill -KILL $pid; wait $pid; echo $?; sleep 0.5",
        dir->path().string());
    EXPECT_EQ(killed.out, "137\n") << killed.err;
    // The job it ran when killed gets SIGTERM from the kernel and removes its partial file
    // (the half second above lets it).
    const auto before = filesUnder(dir->path() / "killed");
    ASSERT_GE(before.size(), 5u);
    ASSERT_LT(before.size(), std::size_t(kJobs - 1)) << "the batch finished before it was killed";
    for (const auto& [name, bytes] : before) EXPECT_EQ(bytes, reference->at(name)) << name;

    const auto rerun =
        runCommand(cliPath() + " batch killed.csv --jobs 2 --threads 2 -q", dir->path().string());
    EXPECT_EQ(rerun.exitCode, 8) << rerun.err;
    const auto summary = readJson(dir->file("killed.summary.json"));
    std::size_t skipped = 0, ran = 0;
    for (const auto& row : summary["results"]) {
        const std::string name = fs::path(row["output"].get<std::string>()).filename().string();
        if (row["status"] == "skipped") {
            ++skipped;
            EXPECT_TRUE(before.count(name)) << name;
        } else if (row["status"] == "ok") {
            ++ran;
            EXPECT_FALSE(before.count(name)) << name << " was complete and ran again";
        }
    }
    EXPECT_EQ(skipped, before.size());
    EXPECT_EQ(skipped + ran, std::size_t(kJobs - 1));
    EXPECT_EQ(filesUnder(dir->path() / "killed"), *reference);
}

TEST_F(Batch, ShardsTogetherMakeTheUnshardedOutputs)
{
    writeInputsAndManifest(*dir, "sharded.csv", "sharded");
    std::size_t jobs = 0;
    for (const char* shard : {"1/3", "2/3", "3/3"}) {
        const auto r =
            runCommand(cliPath() + " batch sharded.csv -q --shard " + shard, dir->path().string());
        EXPECT_EQ(r.exitCode, std::string(shard) == "2/3" ? 8 : 0)
            << shard << ": job 11 is in shard 2\n"
            << r.err;
        const std::string i(1, shard[0]);
        const auto summary = readJson(dir->file("sharded.shard-" + i + "-of-3.summary.json"));
        for (const auto& row : summary["results"])
            EXPECT_EQ((row["job"].get<int>() - 1) % 3 + 1, shard[0] - '0') << row.dump();
        jobs += summary["results"].size();
    }
    EXPECT_EQ(jobs, std::size_t(kJobs));
    EXPECT_EQ(filesUnder(dir->path() / "sharded"), *reference);
}

// A job's summary holds the error line the job printed, not the hint after it (CLI11 follows
// a parse error with "Run with --help for more information.").
TEST_F(Batch, AFailedJobKeepsItsFirstErrorLine)
{
    std::ofstream(dir->file("bogus.csv"))
        << "input,output,options\ns1.nii.gz,bogus/s1.inp,--bogus-option\n";
    const auto r = runCommand(cliPath() + " batch bogus.csv -q", dir->path().string());
    EXPECT_EQ(r.exitCode, 8) << r.err;
    const auto summary = readJson(dir->file("bogus.summary.json"));
    ASSERT_EQ(summary["results"].size(), 1u);
    const std::string error = summary["results"][0]["error"].get<std::string>();
    EXPECT_NE(
        error.find("The following argument was not expected: --bogus-option"), std::string::npos)
        << error;
    EXPECT_EQ(error.find("--help"), std::string::npos) << error;
}

TEST(BatchManifest, BadManifestsFailClearlyBeforeAnyJob)
{
    TempDir dir;
    const std::string cli = cliPath();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"input,outptu\na.nii,a.inp\n", "unknown column 'outptu'"},
        {"input,output\na.nii,a.inp\nb.nii,a.inp\n", "jobs 1 and 2 both write a.inp"},
        {"input,output,options\na.nii,a.inp,--threads 4\n", "--threads is set by the batch"},
        {"input,output,options\na.nii,a.inp,\"--iso 1\n", "line 2: unterminated quote"},
        {"[{\"input\": \"a.nii\", \"output\": 3}]", "job 1: unexpected 'output'"},
        {"[{\"input\": \"a.nii\"", "not valid JSON"},
    };
    for (const auto& [text, message] : cases) {
        std::ofstream(dir.file("m.txt")) << text;
        const auto r = runCommand(cli + " batch m.txt", dir.path().string());
        EXPECT_EQ(r.exitCode, 3) << text;
        EXPECT_NE(r.err.find("m.txt"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << text << " -> " << r.err;
        EXPECT_FALSE(fs::exists(dir.file("m.summary.json")));
    }
    for (const char* shard : {"0/3", "4/3", "x", "1/0"}) {
        std::ofstream(dir.file("m.txt")) << "input,output\n";
        const auto r = runCommand(cli + " batch m.txt --shard " + shard, dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << shard;
        EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
    }
}

// Resume means "the same job is done", not "a file of that name exists": each output records
// its job's digest (input bytes, parameters, version), and a rerun redoes the jobs whose
// digest changed, saying so, and skips the others.
TEST_F(Batch, ARerunRedoesChangedJobsAndSkipsTheSame)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom sphere --dims 24,24,24 --radius 8 -q -o a.nii && " + cli +
                      " phantom sphere --dims 24,24,24 --radius 6 -q -o b.nii",
                  dir.path().string())
                  .exitCode,
        0);
    auto manifest = [&](const std::string& secondIso) {
        std::ofstream(dir.file("m.csv")) << "input,output,options\na.nii,out/a.inp,--iso 150\n"
                                         << "b.nii,out/b.vtu,--iso " << secondIso << "\n"
                                         << "a.nii,out/a.stl,--iso 150\n";
    };
    auto statuses = [&] {
        std::ifstream in(dir.file("m.summary.json"));
        const auto summary = nlohmann::json::parse(in);
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& row : summary["results"])
            out.emplace_back(row["status"].get<std::string>(),
                row["redone"].is_null() ? "" : row["redone"].get<std::string>());
        return out;
    };
    manifest("150");
    auto r = runCommand(cli + " batch m.csv -q", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string firstA = readBytes(dir.file("out/a.inp"));
    // Each job's report is kept beside the summary, and reruns the job byte for byte.
    r = runCommand(
        cli + " mesh --from-report m.reports/2.json -q -o again.vtu", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(readBytes(dir.file("again.vtu")) == readBytes(dir.file("out/b.vtu")));

    // The second line changes: it alone is redone, as a fresh run of its new options makes it.
    manifest("170");
    r = runCommand(cli + " batch m.csv", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto s = statuses();
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].first, "skipped");
    EXPECT_EQ(s[1].first, "ok");
    EXPECT_NE(s[1].second.find("changed"), std::string::npos) << s[1].second;
    EXPECT_NE(r.out.find("redone: "), std::string::npos) << r.out;
    // An .stl cannot hold its job (80 bytes of header): it is always redone, and says why.
    EXPECT_EQ(s[2].first, "ok");
    EXPECT_NE(s[2].second.find("records no job"), std::string::npos) << s[2].second;
    EXPECT_TRUE(readBytes(dir.file("out/a.inp")) == firstA);
    r = runCommand(cli + " mesh b.nii --iso 170 -q -o fresh.vtu", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto afterHeading = [](const std::string& vtu) { return vtu.substr(vtu.find("-->")); };
    EXPECT_TRUE(afterHeading(readBytes(dir.file("out/b.vtu"))) ==
        afterHeading(readBytes(dir.file("fresh.vtu"))));

    // New bytes under an input's name: its job is redone.
    ASSERT_EQ(runCommand(cli + " phantom sphere --dims 24,24,24 --radius 7 -q -o a.nii",
                  dir.path().string())
                  .exitCode,
        0);
    r = runCommand(cli + " batch m.csv -q", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    s = statuses();
    EXPECT_EQ(s[0].first, "ok");
    EXPECT_EQ(s[1].first, "skipped");
    EXPECT_FALSE(readBytes(dir.file("out/a.inp")) == firstA);
    // The same again: all that can be skipped is.
    r = runCommand(cli + " batch m.csv -q", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    s = statuses();
    EXPECT_EQ(s[0].first, "skipped");
    EXPECT_EQ(s[1].first, "skipped");
}

}  // namespace
}  // namespace vdbmesh::test
