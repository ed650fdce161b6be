// `mesh --profile`: the stage table accounts for the whole run as measured from outside, and
// its rows carry CPU time, items and memory.
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <set>

namespace vdbmesh::test {
namespace {

TEST(Profile, TotalIsWithinFivePercentOfTheWallTimeMeasuredOutside)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(
        runCommand(cli + " phantom vertebra --dims 128,128,80 -q -o v.nii.gz", dir.path().string())
            .exitCode,
        0);
    // Leak checking at exit (under ASan) is the sanitizer's time, not the program's.
    const std::string command = "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 " +
        cli + " mesh v.nii.gz --iso 150 -o v.vtu --profile --report r.json -q";
    const auto begin = std::chrono::steady_clock::now();
    const auto r = runCommand(command, dir.path().string());
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "") << "no progress line when stderr is not a terminal";
    std::ifstream in(dir.file("r.json"));
    const auto profile = nlohmann::json::parse(in)["profile"];
    const double total = profile["total_wall_s"].get<double>();
    EXPECT_NEAR(total, wall, 0.05 * wall)
        << "profile total " << total << " s, measured outside " << wall << " s";

    // Every stage once, the mesher's among them, with CPU time and memory; the table shows them.
    std::set<std::string> names;
    double sum = 0;
    for (const auto& s : profile["stages"]) {
        const std::string name = s["stage"].get<std::string>();
        EXPECT_TRUE(names.insert(name).second) << name << " twice";
        EXPECT_GE(s["cpu_s"].get<double>(), 0) << name;
        EXPECT_GT(s["peak_rss_mb"].get<double>(), 0) << name;
        EXPECT_GT(s["rss_mb"].get<double>(), 0) << name;
        EXPECT_LE(s["rss_mb"].get<double>(), s["peak_rss_mb"].get<double>() + 1) << name;
        sum += s["wall_s"].get<double>();
        EXPECT_NE(r.out.find(name), std::string::npos) << name << " missing from the table:\n"
                                                       << r.out;
    }
    EXPECT_NEAR(sum, total, 1e-9);
    for (const char* name : {"startup", "read", "classify", "number", "emit", "fe model", "quality",
             "write", "release"}) {
        EXPECT_TRUE(names.count(name)) << name;
    }
    for (const auto& s : profile["stages"]) {
        if (s["stage"] == "emit") {
            EXPECT_EQ(s["item"], "elements");
            EXPECT_GT(s["items_per_s"].get<double>(), 0);
        }
    }
    EXPECT_NE(r.out.find("total"), std::string::npos) << r.out;
}

// The report says which allocator the run used; the normal build's is jemalloc on huge pages
// (cli/allocator.cpp), and MALLOC_CONF in the environment overrides that, as the README says.
TEST(Profile, ReportNamesTheAllocatorAndItsHugePageMode)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 48,48,40 -q -o v.nii", dir.path().string())
                  .exitCode,
        0);
    auto allocatorOf = [&](const std::string& environment) {
        const auto r =
            runCommand(environment + cli + " mesh v.nii --iso 150 -o v.vtu --report r.json -q",
                dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(dir.file("r.json"));
        return nlohmann::json::parse(in)["allocator"].get<std::string>();
    };
#ifdef VDBMESH_CLI_JEMALLOC
    const std::string normal = allocatorOf("");
    EXPECT_EQ(normal.rfind("jemalloc ", 0), 0u) << normal;
    EXPECT_NE(normal.find(", thp always"), std::string::npos) << normal;
    const std::string without = allocatorOf("MALLOC_CONF=thp:default ");
    EXPECT_NE(without.find(", thp default"), std::string::npos) << without;
#else
    EXPECT_EQ(allocatorOf(""), "glibc malloc")
        << "a build without jemalloc (sanitizers, or -DVDBMESH_JEMALLOC=OFF)";
#endif
}

// The memory guard's estimate (mesh_memory_guard.h) against what it estimates: the resident
// memory a default run needed beyond what the process held when the mesher started, on three
// phantoms that were left out of the estimate's fit. Never above it, never below 1 / 1.3 of it.
TEST(Profile, MemoryEstimateHoldsThePeakWithinAThirdBelowIt)
{
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "a sanitizer's own memory is not what the estimate is of";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)  // clang's way to say it
    GTEST_SKIP() << "a sanitizer's own memory is not what the estimate is of";
#endif
#endif
    TempDir dir;
    const std::string cli = cliPath();
    struct Input
    {
        std::string phantom;
        double iso;
    };
    const Input inputs[] = {{"vertebra --dims 200,200,200 --noise 40", 150},
        {"trabecular --dims 150,150,150 --noise 40 --type int16 --bone-fraction 0.3", 500},
        {"spine --dims 128,128,320 --noise 40", 150}};
    for (const Input& input : inputs) {
        ASSERT_EQ(
            runCommand(cli + " phantom " + input.phantom + " -q -o in.nii", dir.path().string())
                .exitCode,
            0);
        const auto r = runCommand(cli + " mesh in.nii --iso " + std::to_string(input.iso) +
                " --threads 2 -o out.vtu --report r.json -q",
            dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(dir.file("r.json"));
        const auto report = nlohmann::json::parse(in);
        if (report["allocator"].get<std::string>().rfind("jemalloc", 0) != 0)
            GTEST_SKIP() << "the estimate is fitted to jemalloc's peaks, this CLI has "
                         << report["allocator"];
        double held = -1;
        for (const auto& s : report["profile"]["stages"]) {
            if (s["stage"] == "cell mask") held = s["rss_mb"].get<double>();
        }
        ASSERT_GT(held, 0) << input.phantom;
        const double needed = report["peak_rss_mb"].get<double>() - held,
                     estimate = report["profile"]["memory_estimate_mb"].get<double>();
        EXPECT_LE(needed, estimate) << input.phantom;
        EXPECT_GE(1.3 * needed, estimate) << input.phantom;
    }
}

}  // namespace
}  // namespace vdbmesh::test
