// What a mesh file and its report record, end to end: the parameter record that reruns the
// job byte for byte (`mesh --from-report`), the refusals of a rerun on other bytes or with
// other parameters, and the report written when the clean-up leaves nothing to mesh.
#include "support/json_file.h"
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(MeshRecords, FromReportRerunsTheJobByteForByte)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 48,48,40 -q -o v.nii", dir.path().string())
                  .exitCode,
        0);
    const std::string options =
        " --iso 180 --sdf 0.7 --mode hex-pyramid-tet --relax 1 --largest --warp 0.2";
    for (const char* output : {"a.inp", "a.vtu"}) {
        SCOPED_TRACE(output);
        auto r = runCommand(cli + " mesh v.nii -q -o " + output + options + " --report a.json",
            dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string again = std::string("b") + (output + 1);
        r = runCommand(
            cli + " mesh --from-report a.json -q --threads 1 -o " + again, dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(readBytes(dir.file(output)) == readBytes(dir.file(again)))
            << "the rerun differs";
        // Without -o, the recorded output is written again, the same.
        const std::string first = readBytes(dir.file(output));
        std::filesystem::remove(dir.file(output));
        r = runCommand(cli + " mesh --from-report a.json -q", dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(readBytes(dir.file(output)) == first);
    }
    // A parameter that changes the mesh cannot be added: the rerun would not be the job.
    auto r = runCommand(cli + " mesh --from-report a.json -o c.inp --sdf 0.5", dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--sdf"), std::string::npos) << r.err;
    // Other bytes under the recorded name are refused, naming both digests.
    ASSERT_EQ(runCommand(cli + " phantom sphere --dims 32,32,32 -q -o v.nii", dir.path().string())
                  .exitCode,
        0);
    r = runCommand(cli + " mesh --from-report a.json -o c.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("not the input a.json recorded"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("c.inp")));
    r = runCommand(cli + " mesh --from-report missing.json -o c.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
}

TEST(MeshRecords, ReportSaysWhichStepLeftNothing)
{
    // A 20 micron sample of 9 mm^3 against a minimum volume of 20 mm^3: every component goes.
    // The error names the clean-up and its option, not the threshold, and the report still
    // lists what the threshold found.
    TempDir dir;
    DenseImage image;
    image.dims = {40, 40, 40};
    image.geometry.spacing = {0.02, 0.02, 0.02};
    image.values.assign(image.voxelCount(), 0.0f);
    for (int k = 5; k < 35; ++k)
        for (int j = 5; j < 35; ++j)
            for (int i = 5; i < 35; ++i) image.values[image.index(i, j, k)] = 100.0f;
    writeImage(dir.file("core.nii"), image);
    const std::string cli = cliPath();
    auto r = runCommand(cli + " mesh core.nii --iso 63 --min-volume 20 -o core.inp --report r.json",
        dir.path().string());
    EXPECT_EQ(r.exitCode, 5) << r.err;
    EXPECT_NE(r.err.find("the clean-up removed all 1 component(s)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--min-volume"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("lower --iso"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("core.inp")));
    ASSERT_TRUE(std::filesystem::exists(dir.file("r.json")));
    const nlohmann::json report = readJson(dir.file("r.json"));
    EXPECT_EQ(report["prepare"]["components"], 1);
    EXPECT_EQ(report["prepare"]["largest_components"][0]["voxels"], 27000);
    EXPECT_EQ(report["prepare"]["removed_components"], 1);
    EXPECT_NE(report["error"].get<std::string>().find("clean-up"), std::string::npos);
    EXPECT_EQ(report["input"]["sha256"].get<std::string>().size(), 64u);
    // The default island rule keeps it.
    r = runCommand(cli + " mesh core.nii --iso 63 -q -o core.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
}  // namespace vdbmesh::test
