// A NIfTI scan streamed slice by slice into the grid gives what the whole-image path gives:
// the same values at every voxel the mesher reads, the same clean-up report and the same mesh,
// for the voxel types and scalings CT files use, on random volumes and on the shared L3 CT.
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/read/image_io.h"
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

// Random blobs of bone (with cavities and islands) in noisy soft tissue, in air, with a
// geometry that is neither axis-aligned in sign nor unit in spacing.
template<typename T>
void
writeRandomScan(
    const std::string& path, std::array<int, 3> dims, unsigned seed, double slope, double inter)
{
    using Image = itk::Image<T, 3>;
    auto image = Image::New();
    typename Image::SizeType size;
    for (int a = 0; a < 3; ++a) size[a] = itk::SizeValueType(dims[a]);
    image->SetRegions(size);
    typename Image::SpacingType spacing;
    spacing[0] = 0.75, spacing[1] = 0.5, spacing[2] = 1.25;
    image->SetSpacing(spacing);
    typename Image::DirectionType direction;
    direction.SetIdentity();
    direction[0][0] = -1, direction[1][1] = -1;
    image->SetDirection(direction);
    typename Image::PointType origin;
    origin[0] = -10.5, origin[1] = 20.25, origin[2] = -800.0;
    image->SetOrigin(origin);
    image->Allocate();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    struct Blob
    {
        double x, y, z, r;
    };
    std::vector<Blob> blobs;
    for (int b = 0; b < 6; ++b)
        blobs.push_back(
            {unit(rng) * dims[0], unit(rng) * dims[1], unit(rng) * dims[2], 1 + unit(rng) * 6});
    T* v = image->GetBufferPointer();
    for (int k = 0; k < dims[2]; ++k) {
        for (int j = 0; j < dims[1]; ++j) {
            for (int i = 0; i < dims[0]; ++i) {
                double hu = -1000;  // air outside a body that fills most of the box
                if (std::hypot(i - dims[0] / 2.0, j - dims[1] / 2.0) < 0.45 * dims[0])
                    hu = 40 + 60 * (unit(rng) - 0.5);
                for (const auto& b : blobs) {
                    const double d = std::sqrt(
                        (i - b.x) * (i - b.x) + (j - b.y) * (j - b.y) + (k - b.z) * (k - b.z));
                    if (d < b.r)
                        hu = d < 0.4 * b.r ? 0 : 400 + 600 * unit(rng);  // a shell round a cavity
                }
                v[i + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k)] =
                    T(std::lround((hu - inter) / slope));
            }
        }
    }
    auto writer = itk::ImageFileWriter<Image>::New();
    writer->SetFileName(path);
    writer->SetInput(image);
    writer->Update();
    if (slope != 1 || inter != 0) {  // scl_slope and scl_inter: bytes 112 and 116 of the header
        ASSERT_EQ(path.substr(path.size() - 4), ".nii");
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        const float s = float(slope), c = float(inter);
        f.seekp(112);
        f.write(reinterpret_cast<const char*>(&s), 4);
        f.write(reinterpret_cast<const char*>(&c), 4);
    }
}

void
expectSameParts(const std::vector<PrepareReport::Part>& a,
    const std::vector<PrepareReport::Part>& b, const std::string& what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].voxels, b[i].voxels) << what << " " << i;
        EXPECT_EQ(a[i].worldPoint, b[i].worldPoint) << what << " " << i;
    }
}

// streamScan against readImage + prepareField + denseToScan: values, report, mesh.
void
expectStreamMatchesDense(
    const std::string& path, const PrepareParams& params, const std::string& what)
{
    DenseImage image = readImage(path);
    const PrepareReport denseReport = prepareField(image, params);
    const Scan dense = denseToScan(image);
    ASSERT_TRUE(canStreamScan(path)) << what;
    const StreamedScan streamed = streamScan(path, params);

    EXPECT_EQ(streamed.scan.indexBox, dense.indexBox) << what;
    EXPECT_EQ(streamed.scan.geometry.origin, dense.geometry.origin) << what;
    EXPECT_EQ(streamed.scan.geometry.spacing, dense.geometry.spacing) << what;
    EXPECT_EQ(streamed.scan.geometry.direction, dense.geometry.direction) << what;
    EXPECT_EQ(streamed.scan.grid->transform(), dense.grid->transform()) << what;
    EXPECT_EQ(streamed.scan.grid->background(), dense.grid->background()) << what;
    expectSameParts(streamed.report.components, denseReport.components, what + " components");
    expectSameParts(streamed.report.cavities, denseReport.cavities, what + " cavities");
    EXPECT_EQ(streamed.report.removedVoxels, denseReport.removedVoxels) << what;
    EXPECT_EQ(streamed.report.filledVoxels, denseReport.filledVoxels) << what;

    // Every voxel next to an inside voxel (after the clean-up) reads the same; the others read
    // below iso in both.
    const auto& d = image.dims;
    auto acc = streamed.scan.grid->getConstAccessor();
    std::size_t differing = 0, compared = 0;
    for (int k = 0; k < d[2]; ++k) {
        for (int j = 0; j < d[1]; ++j) {
            for (int i = 0; i < d[0]; ++i) {
                bool near = false;
                for (int dk = -1; dk <= 1 && !near; ++dk)
                    for (int dj = -1; dj <= 1 && !near; ++dj)
                        for (int di = -1; di <= 1 && !near; ++di) {
                            const int a = i + di, b = j + dj, c = k + dk;
                            if (a < 0 || b < 0 || c < 0 || a >= d[0] || b >= d[1] || c >= d[2])
                                continue;
                            near = double(image.values[image.index(a, b, c)]) >= params.iso;
                        }
                const float got = acc.getValue(openvdb::Coord(i, j, k)),
                            want = image.values[image.index(i, j, k)];
                if (near) {
                    ++compared;
                    differing += got != want;
                } else {
                    differing += double(got) >= params.iso;
                }
            }
        }
    }
    EXPECT_EQ(differing, 0u) << what;
    EXPECT_GT(compared, 100u) << what << ": the volume has almost no bone";

    for (ElementMode mode : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET}) {
        MeshParams mp;
        mp.iso = params.iso;
        mp.mode = mode;
        const VolumeMesh a = meshScan(streamed.scan, mp), b = meshScan(dense, mp);
        EXPECT_GT(a.elementCount(), 0u) << what;
        EXPECT_EQ(a.nodes, b.nodes) << what;
        EXPECT_EQ(a.hexes, b.hexes) << what;
        EXPECT_EQ(a.tets, b.tets) << what;
        EXPECT_EQ(a.pyramids, b.pyramids) << what;
    }
}

TEST(StreamScan, MatchesTheWholeImageReadOnRandomScansOfEveryVoxelType)
{
    TempDir dir;
    std::vector<PrepareParams> variants(5);
    for (auto& p : variants) p.iso = 250, p.minVolumeMm3 = 0;  // variant 0: no clean-up
    variants[1].minVolumeMm3 = 20;
    variants[2].keepLargest = true;
    variants[3].fillCavities = true;
    variants[4].fillCavities = true, variants[4].minVolumeMm3 = 5;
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
    for (const std::string options : {"--iso 250", "--iso 250 --largest --fill-cavities"}) {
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
