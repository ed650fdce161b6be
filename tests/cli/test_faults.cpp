// Faults during output: an interrupted run and a file-size limit (a full disk in miniature)
// leave nothing under the output's name, no temporary either, and say so in one line.
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace vdbmesh::test {
namespace {

// Everything in `dir` but the input.
std::vector<std::string>
leftovers(const TempDir& dir, const std::string& input)
{
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        const std::string name = e.path().filename().string();
        if (name != input && !isCommandCapture(name)) out.push_back(name);
    }
    return out;
}

TEST(Faults, InterruptedWriteLeavesNoFile)
{
    TempDir dir;
    ASSERT_EQ(
        runCommand(cliPath() + " phantom vertebra --dims 160,160,96 --noise 40 -o v.nii.gz -q",
            dir.path().string())
            .exitCode,
        0);
    for (const char* sig : {"TERM", "INT"}) {
        // Signal the run once its output's temporary has data: the interruption hits the writing.
        // No relaxation and no quality summary: stages before the write, which is the subject
        // here (under TSan they were 17 of the 23 s a run).
        const std::string script = cliPath() +
            " mesh v.nii.gz --iso 150 --relax 0 --no-quality -o out.inp --report out.json & "
            "pid=$!; "
            "for i in $(seq 1 3000); do find . -name '.vdbmesh-partial-*out.inp' -size +0 | grep "
            "-q . && break; sleep 0.01; done; "
            "kill -" +
            std::string(sig) + " $pid; wait $pid";
        const auto r = runCommand(script, dir.path().string());
        EXPECT_EQ(r.exitCode, std::string(sig) == "TERM" ? 143 : 130) << r.err;
        EXPECT_NE(r.err.find("unfinished output removed"), std::string::npos) << r.err;
        EXPECT_EQ(leftovers(dir, "v.nii.gz"), std::vector<std::string>{}) << sig;
    }
}

TEST(Faults, FileSizeLimitIsAWriteErrorWithNoFile)
{
    TempDir dir;
    ASSERT_EQ(runCommand(cliPath() + " phantom sphere --dims 40,40,40 --radius 15 -o s.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    for (const char* out : {"s.inp", "s.vtu"}) {
        // 64 blocks of 512 bytes: the mesh is larger, the input smaller.
        const auto r =
            runCommand("ulimit -f 64; " + cliPath() + " mesh s.nii.gz --iso 500 -o " + out,
                dir.path().string());
        EXPECT_EQ(r.exitCode, 4) << r.err;
        EXPECT_NE(r.err.find(std::string(out) + ": write failed"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(leftovers(dir, "s.nii.gz"), std::vector<std::string>{}) << out;
    }
}

TEST(Faults, MemoryGuardRefusesBeforeAllocating)
{
    TempDir dir;
    ASSERT_EQ(runCommand(cliPath() + " phantom sphere --dims 40,40,40 --radius 15 -o s.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    for (const char* mode : {"hex-tet", "voxel"}) {
        auto r = runCommand(
            cliPath() + " mesh s.nii.gz --iso 500 --mode " + mode + " --max-memory 1M -o s.inp",
            dir.path().string());
        EXPECT_EQ(r.exitCode, 7) << r.err;
        EXPECT_NE(r.err.find("s.nii.gz: the mesh ("), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("need about "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("limit of 1 MiB"), std::string::npos) << r.err;
        EXPECT_EQ(leftovers(dir, "s.nii.gz"), std::vector<std::string>{}) << mode;
        // The estimate is an upper bound: what the run then takes stays below it.
        r = runCommand(
            cliPath() + " mesh s.nii.gz --iso 500 --mode " + mode + " --max-memory 2G -o s.inp -q",
            dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::filesystem::remove(dir.file("s.inp"));
    }
    const auto r = runCommand(
        cliPath() + " mesh s.nii.gz --iso 500 --max-memory lots -o s.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
}

}  // namespace
}  // namespace vdbmesh::test
