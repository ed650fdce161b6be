// The --grids output (classification_grids.h): the .vdb that shows which corners are inside
// and how every cell was classified, read back by OpenVDB's own Python binding.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace vdbmesh::test {
namespace {

const std::string kGridsPython = "/usr/bin/python3";

// --grids: OpenVDB's own Python binding reads the .vdb, and the inside corners and every
// cell's case recomputed from its "scan" grid with numpy agree with the grids; full cells are
// the hex-tet mesh's hexes.
TEST(ClassificationGrids, AgreeWithTheScanTheyCameFromAndWithTheMesh)
{
    if (runCommand(kGridsPython + " -c 'import pyopenvdb, numpy'", ".").exitCode != 0) {
        GTEST_SKIP() << "OpenVDB's Python binding is not installed (apt-get install "
                        "python3-openvdb; scripts/setup.sh does)";
    }
    TempDir dir;
    const std::string cli = cliPath();
    const auto r = runCommand(cli +
            " phantom vertebra --dims 48,48,32 --spacing 1.5,1.5,1.25 -q -o v.nii.gz && " + cli +
            " mesh v.nii.gz --iso 150 -q -o v.inp --grids v.vdb --report r.json && " +
            kGridsPython + " " VDBMESH_SOURCE_DIR "/tests/support/read_vdb_grids.py v.vdb 150",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto g = nlohmann::json::parse(r.out);
    EXPECT_EQ(g["grids"].size(), 3u);
    EXPECT_GT(g["inside_active"].get<int>(), 0);
    EXPECT_EQ(g["inside_active"], g["inside_recomputed"]);
    EXPECT_EQ(g["full_cells"], g["full_recomputed"]);
    EXPECT_EQ(g["cut_cells"], g["cut_recomputed"]);
    EXPECT_GT(g["cut_cells"].get<int>(), 0);
    std::ifstream reportFile(dir.file("r.json"));
    const auto report = nlohmann::json::parse(reportFile);
    // Every full cell is a hex, or six Kuhn tets where the relaxation split it.
    EXPECT_EQ(g["full_cells"].get<std::size_t>(),
        report["counts"]["hexes"].get<std::size_t>() +
            report["counts"]["relax"]["split_hexes"].get<std::size_t>());
    EXPECT_EQ(g["voxel_size"], nlohmann::json({1.5, 1.5, 1.25}));
    // The same grids, the same bytes: OpenVDB's random UUID is replaced by one from the content.
    const auto again = runCommand(
        cli + " mesh v.nii.gz --iso 150 -q -o v2.inp --grids v2.vdb", dir.path().string());
    ASSERT_EQ(again.exitCode, 0) << again.err;
    const std::string first = readBytes(dir.file("v.vdb")), second = readBytes(dir.file("v2.vdb"));
    EXPECT_TRUE(first == second) << "two runs wrote different .vdb files";
    EXPECT_EQ(first.substr(21 + 14, 1), "8") << "not a version-8 UUID: " << first.substr(21, 36);
    const auto bad =
        runCommand(cli + " mesh v.nii.gz --iso 150 -q -o w.inp --grids w.nii", dir.path().string());
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--grids w.nii"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace vdbmesh::test
