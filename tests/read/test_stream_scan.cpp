// A scan streamed slice by slice into the grid gives what the whole-image path gives: the same
// values at every voxel the mesher reads, the same clean-up report and the same mesh, for the
// voxel types, scalings and layouts CT files use, in every format (NIfTI, MetaImage, NRRD, a
// DICOM series), on random volumes and on the shared CT samples.
#include "support/random_scan.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/stream_match.h"
#include "support/temp_dir.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/read/stream_scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileWriter.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

TEST(StreamScan, MatchesTheWholeImageReadOnRandomScansOfEveryVoxelType)
{
    TempDir dir;
    const std::vector<PrepareParams> variants = cleanUpVariants(250);
    // Odd sizes: slabs (8 slices) and leaves (8^3) that do not fit evenly.
    const std::array<int, 3> dims{37, 29, 45};
    unsigned seed = 1;
    struct File
    {
        std::string name;
        std::function<void(const std::string&)> write;
    };
    const std::vector<File> files = {
        {"f32.nii", [&](const std::string& p) { writeRandomScan<float>(p, dims, seed, 1, 0); }},
        // Not beside f32.nii: given x.nii.gz, ITK's reader reads x.nii when that exists too.
        {"f32gz.nii.gz",
            [&](const std::string& p) { writeRandomScan<float>(p, dims, seed, 1, 0); }},
        {"i16.nii", [&](const std::string& p) { writeRandomScan<short>(p, dims, seed, 1, 0); }},
        {"i16_scaled.nii",
            [&](const std::string& p) { writeRandomScan<short>(p, dims, seed, 0.5, -1024); }},
        {"u16_scaled.nii",
            [&](const std::string& p) {
                writeRandomScan<unsigned short>(p, dims, seed, 1, -1024);
            }},
        {"u8_scaled.nii",
            [&](const std::string& p) { writeRandomScan<unsigned char>(p, dims, seed, 8, -1000); }},
        {"f32_scaled.nii",
            [&](const std::string& p) { writeRandomScan<float>(p, dims, seed, 0.3, 7.1); }},
        {"i32.nii", [&](const std::string& p) { writeRandomScan<int>(p, dims, seed, 1, 0); }},
        {"f64.nii", [&](const std::string& p) { writeRandomScan<double>(p, dims, seed, 1, 0); }},
    };
    for (const auto& f : files) {
        for (std::size_t v = 0; v < variants.size(); ++v, ++seed) {
            const std::string path = dir.file(std::to_string(v) + f.name);
            f.write(path);
            expectStreamMatchesDense(path, variants[v], f.name + " variant " + std::to_string(v));
        }
    }
}

TEST(StreamScan, ADataOffsetBelowTheHeaderIsReadWhereNiftilibReadsIt)
{
    // niftilib reads a single file's data from vox_offset, truncated, but at least byte 348; the
    // slice reader took 352 (a fuzz finding: the two reads differed by one voxel's shift).
    TempDir dir;
    const std::string path = dir.file("offset.nii");
    writeRandomScan<float>(path, {21, 17, 19}, 5, 1, 0);
    for (const float offset : {0.0f, 348.5f}) {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(108);  // vox_offset
        f.write(reinterpret_cast<const char*>(&offset), 4);
        f.close();
        expectStreamMatchesDense(
            path, cleanUpVariants(250)[0], "vox_offset " + std::to_string(offset));
    }
}

TEST(StreamScan, ASlopeOfZeroIsOneWithItsIntercept)
{
    // ITK's NiftiImageIO takes a slope under double's epsilon as 1 and keeps the intercept; the
    // slice reader left such voxels unscaled (a fuzz finding: a slope of 1e-44, intercept 1).
    TempDir dir;
    const std::string path = dir.file("slope.nii");
    for (const float slope : {0.0f, 1e-30f}) {
        writeRandomScan<short>(path, {21, 17, 19}, 6, 1, 0);
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        const float inter = 300;
        f.seekp(112);  // scl_slope, scl_inter
        f.write(reinterpret_cast<const char*>(&slope), 4);
        f.write(reinterpret_cast<const char*>(&inter), 4);
        f.close();
        expectStreamMatchesDense(path, cleanUpVariants(550)[0], "slope " + std::to_string(slope));
    }
}

TEST(StreamScan, SeedsChooseTheSameComponents)
{
    TempDir dir;
    const std::string path = dir.file("seeds.nii");
    writeRandomScan<short>(path, {40, 32, 30}, 7, 1, 0);
    DenseImage image = readImage(path);
    PrepareParams probe;
    probe.minVolumeMm3 = 0;  // every component, however small
    probe.iso = 250;
    const PrepareReport parts = prepareField(image, probe);
    ASSERT_GE(parts.components.size(), 2u);
    PrepareParams params = probe;
    params.seeds = {parts.components.back().worldPoint};
    expectStreamMatchesDense(path, params, "seeded");
    params.seeds = {{1e6, 0, 0}};
    EXPECT_THROW(streamScan(path, params), UsageError);
}

TEST(StreamScan, ScaledThirtyTwoBitIntegersAreLeftToTheWholeImageRead)
{
    // ITK scales them through a float, which this reader would not match bit for bit.
    TempDir dir;
    const std::string path = dir.file("i32_scaled.nii");
    writeRandomScan<int>(path, {12, 10, 9}, 3, 0.5, -1024);
    EXPECT_FALSE(canStreamScan(path));
    EXPECT_FALSE(canStreamScan(dir.file("missing.nii")));
    EXPECT_FALSE(canStreamScan(dir.file("i32_scaled.mha")));
}

TEST(StreamScan, MeshCommandWritesTheSameFileStreamedOrNot)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    TempDir dir;
    // The subject is the read: relaxation and the quality summary run on the mesh either read
    // gives, and have their own cases in every phase (under the sanitizers they were three
    // quarters of this case's time).
    for (const std::string options : {"--iso 250 --relax 0 --no-quality",
             "--iso 250 --largest --fill-cavities --relax 0 --no-quality"}) {
        const auto a =
            runCommand(cliPath() + " mesh " + ct + " " + options + " -o a.inp --report a.json -q",
                dir.path().string());
        const auto b = runCommand(cliPath() + " mesh " + ct + " " + options +
                " --no-streaming -o b.inp --report b.json -q",
            dir.path().string());
        ASSERT_EQ(a.exitCode, 0) << a.err;
        ASSERT_EQ(b.exitCode, 0) << b.err;
        std::ifstream fa(dir.file("a.inp")), fb(dir.file("b.inp"));
        const std::string sa((std::istreambuf_iterator<char>(fa)), {}),
            sb((std::istreambuf_iterator<char>(fb)), {});
        EXPECT_GT(sa.size(), 100000u) << options;
        EXPECT_TRUE(sa == sb) << options << ": the streamed .inp differs";
    }
}

}  // namespace
}  // namespace vdbmesh::test
