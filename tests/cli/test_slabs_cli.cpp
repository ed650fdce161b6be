// `vdbmesh mesh --slabs N` end to end: the files of 1, 2 and 7 slabs are those of the whole
// run, byte for byte, and so are their reports' counts, FE sets and quality summaries (from the
// slabs' parts, never the whole mesh, where nothing needs it whole), on the shared L3 CT (every
// mode, order 2, a label map, a deck with plates), on a spine phantom in every mesh format and
// on a 300^3 trabecular core; the report says how it was cut; what slabs cannot do yet is
// refused.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace vdbmesh::test {
namespace {

// Meshes `input` with `options` whole and in each of `counts` slabs to `extension`'s format
// and expects the same bytes, and the same counts, FE sets and quality in the report.
void
expectSameBytesInSlabs(const TempDir& dir, const std::string& input, const std::string& options,
    const std::string& extension, const std::vector<int>& counts = {1, 2, 7})
{
    const auto meshed = [&](int slabs) {
        const std::string out = "out" + std::to_string(slabs) + extension;
        const auto r = runCommand(cliPath() + " mesh " + input + " " + options + " --slabs " +
                std::to_string(slabs) + " -q -o " + out + " --report r.json",
            dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << options << " --slabs " << slabs << ": " << r.err;
        if (r.exitCode != 0) return std::pair<std::string, std::string>("failed", "failed");
        std::ifstream in(dir.file("r.json"));
        const auto report = nlohmann::json::parse(in);
        return std::pair(readBytes(dir.file(out)),
            nlohmann::json{report["counts"], report["fe"], report["quality"]}.dump());
    };
    const auto whole = meshed(0);
    ASSERT_EQ(whole.second.find("null"), std::string::npos)
        << options << ": a report with the counts, the FE sets and the quality summary";
    for (int slabs : counts) {
        const auto sliced = meshed(slabs);
        EXPECT_TRUE(sliced.first == whole.first)
            << options << " " << extension << ": " << slabs << " slabs";
        EXPECT_EQ(sliced.second, whole.second)
            << options << " " << extension << ": " << slabs << " slabs' report";
    }
}

TEST(SlabsCli, SameBytesAsWholeOnTheL3Ct)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    VDBMESH_REQUIRE_SHARED(parts, "tptbox-l3-ct/sub-ct_seg-subreg_label-22_msk.nii.gz");
    TempDir dir;
    expectSameBytesInSlabs(dir, ct, "--iso 250", ".inp");
    // The other modes and models likewise: in one slab (the slab code with no cut), in two, and
    // in the most (each slab's mesh is then the smallest, its ghosts the largest share of it).
    for (const std::string& options : std::vector<std::string>{"--iso 250 --mode tet",
             "--iso 250 --mode hex-pyramid-tet --dialect calculix", "--iso 250 --order 2",
             "--iso 250 --largest --material 10000,0.3 --deck compression --displacement 0.1 "
             "--plates",
             "--labels " + parts + " --material 10000,0.3"}) {
        expectSameBytesInSlabs(dir, ct, options, ".inp");
    }
}

TEST(SlabsCli, SameBytesAsWholeInEveryFormat)
{
    TempDir dir;
    ASSERT_EQ(runCommand(cliPath() + " phantom spine --dims 48,48,160 --noise 40 -q -o spine.nii",
                  dir.path().string())
                  .exitCode,
        0);
    expectSameBytesInSlabs(dir, "spine.nii", "--iso 150", ".inp");
    // The other writers take the same mesh: the most slabs are enough.
    for (const std::string extension : {".vtu", ".msh", ".stl", ".ply"})
        expectSameBytesInSlabs(dir, "spine.nii", "--iso 150", extension, {7});
    expectSameBytesInSlabs(dir, "spine.nii", "--iso 150 --compress", ".vtu", {7});
    // The surface of a mesh with pyramids, which own no boundary face.
    expectSameBytesInSlabs(dir, "spine.nii", "--iso 150 --mode hex-pyramid-tet", ".ply", {7});
    // RAS flips x and y after the slabs measured the quality: exactly, so the same summary;
    // the parts are read back flipped, into the FE sets too. A material without a load step
    // is written from the parts as well.
    expectSameBytesInSlabs(dir, "spine.nii", "--iso 150 --ras", ".vtu", {7});
    expectSameBytesInSlabs(dir, "spine.nii", "--iso 150 --ras --material 10000,0.3", ".inp", {7});
}

// 300^3 voxels of trabecular bone: 37 leaf layers, so 7 slabs of five or six layers each, every
// cut through plates and rods that the relaxation moves across it. Pores of 120 voxels and a
// bone fraction of 0.05 keep it to 7 million elements (the default phantom's 0.8 mm pores at
// this size give 26 million, a minute a run in this build).
TEST(SlabsCli, SameBytesAsWholeOnATrabecularCore)
{
    TempDir dir;
    ASSERT_EQ(runCommand(cliPath() +
                      " phantom trabecular --dims 300,300,300 --cell-size 2.4 --bone-fraction "
                      "0.05 --noise 40 --type int16 -q -o core.nii",
                  dir.path().string())
                  .exitCode,
        0);
    expectSameBytesInSlabs(dir, "core.nii", "--iso 500", ".vtu");
}

TEST(SlabsCli, ReportSaysHowTheRunWasCut)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom spine --dims 48,48,200 -q -o spine.nii && " + cli +
                      " mesh spine.nii --iso 150 --slabs 3 -q -o s.vtu --report r.json",
                  dir.path().string())
                  .exitCode,
        0);
    std::ifstream in(dir.file("r.json"));
    const auto report = nlohmann::json::parse(in);
    EXPECT_EQ(report["profile"]["slabs"], 3);
    EXPECT_EQ(report["profile"]["slab_ghost_cells"], 32);
    EXPECT_EQ(report["parameters"].count("mesh.slabs"), 0u)
        << "like the thread count, not a parameter of the mesh";
}

// A run whose whole mesh's estimate is past --max-memory but fits in slabs is meshed in slabs,
// says so on stderr and in the report (not in the file: the same bytes), and one that fits in
// no slabs is refused as before (exit 7, no file). A tall, narrow trabecular core (64 leaf
// layers): each of a few slabs is a small share of it with its ghosts, and what the stages
// after the slabs keep of the whole mesh is small beside a slab's relaxation.
TEST(SlabsCli, AMeshPastTheMemoryLimitIsMeshedInSlabsInstead)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli +
                      " phantom trabecular --dims 64,64,512 --spacing 0.02,0.02,0.02 --noise 40 "
                      "--type int16 -q -o t.nii",
                  dir.path().string())
                  .exitCode,
        0);
    const auto estimateOf = [&](const std::string& options, const std::string& out) {
        const auto r =
            runCommand(cli + " mesh t.nii --iso 500 -q -o " + out + " --report r.json " + options,
                dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(dir.file("r.json"));
        return nlohmann::json::parse(in)["profile"]["memory_estimate_mb"].get<double>();
    };
    const double whole = estimateOf("", "whole.vtu"), inSlabs = estimateOf("--slabs 2", "s.vtu");
    ASSERT_LT(inSlabs + 2, whole) << "no window between the two estimates to test in";

    const std::string between = std::to_string(int((whole + inSlabs) / 2)) + "M";
    const auto r = runCommand(
        cli + " mesh t.nii --iso 500 -o auto.vtu --report r.json --max-memory " + between,
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("vdbmesh: note: t.nii: the whole mesh needs about"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("slabs"), std::string::npos) << r.err;
    std::ifstream in(dir.file("r.json"));
    const auto profile = nlohmann::json::parse(in)["profile"];
    EXPECT_GE(profile["slabs"].get<int>(), 2);
    EXPECT_NE(
        profile["slabs_why"].get<std::string>().find("more than the limit"), std::string::npos);
    EXPECT_LE(profile["memory_estimate_mb"].get<double>(), double(int((whole + inSlabs) / 2)));
    EXPECT_TRUE(readBytes(dir.file("auto.vtu")) == readBytes(dir.file("whole.vtu")));

    // Below what any number of slabs needs (their estimate stops falling at a few MiB of
    // mesh a slab, well above 1 MiB).
    const auto refused =
        runCommand(cli + " mesh t.nii --iso 500 -q -o no.vtu --max-memory 1M", dir.path().string());
    EXPECT_EQ(refused.exitCode, 7) << refused.err;
    EXPECT_NE(refused.err.find("even in"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::ifstream(dir.file("no.vtu")).good());
}

TEST(SlabsCli, VoxelModeAndTheWarpAreRefused)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 32,32,32 -q -o v.nii", dir.path().string())
                  .exitCode,
        0);
    for (const std::string options : {"--mode voxel", "--warp 0.2"}) {
        const auto r = runCommand(
            cli + " mesh v.nii --iso 150 --slabs 2 " + options + " -o v.inp", dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << options;
        EXPECT_NE(r.err.find("--slabs"), std::string::npos) << r.err;
        EXPECT_FALSE(std::ifstream(dir.file("v.inp")).good()) << options << ": no output file";
    }
}

}  // namespace
}  // namespace vdbmesh::test
