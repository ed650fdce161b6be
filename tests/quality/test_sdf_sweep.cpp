// The SDF sweep (Table 3 for any scan): what smoothness costs, on a phantom.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/quality/sdf_sweep.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace vdbmesh::test {
namespace {

TEST(SdfSweep, ParsesRangesAndLists)
{
    EXPECT_EQ(parseSdfList("0:1:0.25"), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
    EXPECT_EQ(parseSdfList("0:1:0.1").size(), 11u);
    EXPECT_EQ(parseSdfList("0.2,1"), (std::vector<double>{0.2, 1}));
    EXPECT_THROW(parseSdfList("0:2:0.5"), UsageError);
    EXPECT_THROW(parseSdfList("x"), UsageError);
    EXPECT_THROW(parseSdfList("1:0:0.1"), UsageError);
    // Fuzz finding: a tiny step overflowed the value count (undefined behaviour, then a loop
    // of ~2^31 meshes). Now refused, with the limit in the message.
    EXPECT_THROW(parseSdfList("0:1:1e-300"), UsageError);
    EXPECT_EQ(parseSdfList("0:0.999:0.001").size(), std::size_t(kMaxSweepSdfs));
    EXPECT_THROW(parseSdfList("0:1:0.001"), UsageError);
}

TEST(SdfSweep, ShiftsShrinkToZeroAtSdfOne)
{
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {48, 48, 20};
    p.noise = 40;
    p.spacing = {{1.0, 1.0, 1.5}};
    MeshParams params;
    params.iso = 150;
    ImproveParams unimproved;  // the mesher's own nodes, unrelaxed
    unimproved.relaxPasses = 0;
    const auto rows = sweepSdf(denseToScan(makePhantom(p)), params, unimproved, {0.0, 0.5, 1.0});
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].meanShift, 0.0);
    EXPECT_EQ(rows[2].maxShift, 0.0);
    EXPECT_GT(rows[0].meanShift, rows[1].meanShift);
    // A midpoint is at most half an edge from the interpolated point .
    const double edge =
        1.5 / std::cbrt(1.0 * 1.0 * 1.5);  // the longest edge, in the sweep's voxel unit
    EXPECT_LE(rows[0].maxShift, 0.5 * edge + 1e-9);
    for (const auto& r : rows) {
        EXPECT_EQ(r.elements, rows[0].elements) << "the topology does not depend on the SDF";
        EXPECT_EQ(r.errors, 0u);
        EXPECT_GT(r.cutCellElements, 0u);
    }
    EXPECT_LE(rows[0].warnings, rows[2].warnings);
    const std::string csv = sweepCsv(rows);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
    const std::string svg = sweepSvg(rows, "t", true);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    EXPECT_NE(svg.find("Table 3"), std::string::npos);
}

TEST(SdfSweep, CommandWritesCsvAndPlot)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom sphere --dims 24,24,24 --radius 8 -o s.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    auto r = runCommand(
        cli + " sweep s.nii.gz --iso 500 --sdf 0:1:0.5 -o t.csv --plot t.svg", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(" 0.50 "), std::string::npos) << r.out;
    const std::string csv = readBytes(dir.file("t.csv"));
    EXPECT_EQ(csv.rfind("sdf,elements,", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
    EXPECT_NE(readBytes(dir.file("t.svg")).find("</svg>"), std::string::npos);
    r = runCommand(cli + " sweep s.nii.gz --iso 500 --sdf 2 -o u.csv", dir.path().string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_FALSE(std::filesystem::exists(dir.file("u.csv")));
}

}  // namespace
}  // namespace vdbmesh::test
