// The trabecular phantom (phantom.h): the asked bone fraction to one voxel, one face-connected
// piece reaching every side (found here by a flood fill of its own), walls a few voxels thick
// with partial-volume edges, noise that never moves a voxel across the middle grey value, the
// same voxels for a seed on any thread count, integer files that hold the values, and clear
// refusals. Then it meshes into one valid solid.
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/temp_dir.h"

#include "vdbmesh/mesh/mesh_components.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace vdbmesh::test {
namespace {

PhantomParams
core(double fraction, int size = 64)
{
    PhantomParams p;
    p.shape = PhantomShape::TRABECULAR;
    p.dims = {size, size, size};
    p.spacing = {{0.025, 0.025, 0.025}};
    p.cellSize = 0.6;
    p.boneFraction = fraction;
    return p;
}

std::vector<std::uint8_t>
boneOf(const DenseImage& image, double middle)
{
    std::vector<std::uint8_t> bone(image.voxelCount());
    for (std::size_t v = 0; v < bone.size(); ++v) bone[v] = image.values[v] > middle;
    return bone;
}

/// Voxels of the 6-connected piece holding `start`, and which sides of the volume it reaches.
std::size_t
floodFill(const std::vector<std::uint8_t>& bone, const std::array<int, 3>& dims, std::size_t start,
    bool sides[6])
{
    std::vector<std::uint8_t> seen(bone.size());
    std::vector<std::size_t> stack{start};
    seen[start] = 1;
    std::size_t count = 0;
    const std::size_t stride[3] = {1, std::size_t(dims[0]), std::size_t(dims[0]) * dims[1]};
    while (!stack.empty()) {
        const std::size_t v = stack.back();
        stack.pop_back();
        ++count;
        const int index[3] = {int(v % dims[0]), int((v / dims[0]) % dims[1]),
            int(v / (std::size_t(dims[0]) * dims[1]))};
        for (int a = 0; a < 3; ++a) {
            sides[2 * a] = sides[2 * a] || index[a] == 0;
            sides[2 * a + 1] = sides[2 * a + 1] || index[a] == dims[a] - 1;
            for (int step : {-1, 1}) {
                const int n = index[a] + step;
                if (n < 0 || n >= dims[a]) continue;
                const std::size_t w = step < 0 ? v - stride[a] : v + stride[a];
                if (bone[w] && !seen[w]) {
                    seen[w] = 1;
                    stack.push_back(w);
                }
            }
        }
    }
    return count;
}

/// The bone left after `steps` erosions by the 6-neighbourhood (the volume's sides count as
/// bone, so that walls cut by them are not thinned from there).
std::size_t
erodedBone(std::vector<std::uint8_t> bone, const std::array<int, 3>& dims, int steps)
{
    const std::size_t stride[3] = {1, std::size_t(dims[0]), std::size_t(dims[0]) * dims[1]};
    for (int s = 0; s < steps; ++s) {
        std::vector<std::uint8_t> next(bone.size());
        for (std::size_t v = 0; v < bone.size(); ++v) {
            if (!bone[v]) continue;
            const int index[3] = {int(v % dims[0]), int((v / dims[0]) % dims[1]),
                int(v / (std::size_t(dims[0]) * dims[1]))};
            bool keep = true;
            for (int a = 0; a < 3 && keep; ++a) {
                if (index[a] > 0 && !bone[v - stride[a]]) keep = false;
                if (index[a] < dims[a] - 1 && !bone[v + stride[a]]) keep = false;
            }
            next[v] = keep;
        }
        bone.swap(next);
    }
    std::size_t left = 0;
    for (auto b : bone) left += b;
    return left;
}

TEST(TrabecularPhantom, BoneIsTheAskedFractionInOnePieceReachingEverySide)
{
    for (double fraction : {0.1, 0.2, 0.35}) {
        const DenseImage image = makePhantom(core(fraction));
        const auto bone = boneOf(image, trabecularMiddleGrey(VoxelType::FLOAT32));
        std::size_t count = 0, first = bone.size();
        for (std::size_t v = 0; v < bone.size(); ++v) {
            count += bone[v];
            if (bone[v] && first == bone.size()) first = v;
        }
        // Walls the sides cut off are given back nearer the structure: the fraction holds to the
        // few voxels of the last fragment that joined.
        const double asked = fraction * double(bone.size());
        EXPECT_NEAR(double(count), asked, 1 + asked / 1000) << fraction;
        bool sides[6] = {};
        EXPECT_EQ(floodFill(bone, image.dims, first, sides), count) << fraction;
        for (int s = 0; s < 6; ++s) EXPECT_TRUE(sides[s]) << "side " << s << ", " << fraction;
    }
}

TEST(TrabecularPhantom, WallsAreAFewVoxelsThickWithPartialVolumeEdges)
{
    const DenseImage image = makePhantom(core(0.2));
    const auto bone = boneOf(image, 500);
    const std::size_t all = erodedBone(bone, image.dims, 0);
    // Most of the bone is over two voxels thick, nearly none over ten: at 25 micron, 0.06 to
    // 0.25 mm, trabecular thickness.
    EXPECT_GT(erodedBone(bone, image.dims, 1), all / 3);
    EXPECT_LT(erodedBone(bone, image.dims, 5), all / 1000);
    // The edges are grey: every voxel between marrow and bone is on a wall's edge, and there
    // are about as many as the walls have surface voxels.
    std::size_t grey = 0;
    for (float v : image.values) grey += v > 1 && v < 999;
    EXPECT_GT(grey, (all - erodedBone(bone, image.dims, 1)) / 2);
}

TEST(TrabecularPhantom, NoiseNeverCarriesAVoxelAcrossTheMiddleAndFollowsTheSeed)
{
    PhantomParams p = core(0.2, 48);
    p.noise = 80;
    p.seed = 5;
    const DenseImage noisy = makePhantom(p);
    p.noise = 0;
    const DenseImage clean = makePhantom(p);
    EXPECT_EQ(boneOf(noisy, 500), boneOf(clean, 500));
    // The marrow far from any wall (0 without noise) spreads by the noise's deviation.
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t v = 0; v < clean.values.size(); ++v) {
        if (clean.values[v] != 0) continue;
        sum += noisy.values[v];
        sum2 += double(noisy.values[v]) * noisy.values[v];
        ++n;
    }
    const double mean = sum / double(n), sd = std::sqrt(sum2 / double(n) - mean * mean);
    EXPECT_NEAR(sd, 80, 8);
    EXPECT_NEAR(mean, 0, 4);

    p.noise = 80;
    DenseImage oneThread;
    {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        oneThread = makePhantom(p);
    }
    EXPECT_EQ(oneThread.values, noisy.values);
    p.seed = 6;
    EXPECT_NE(makePhantom(p).values, noisy.values);
}

TEST(TrabecularPhantom, IntegerFilesHoldTheValues)
{
    TempDir dir;
    for (VoxelType type : {VoxelType::UINT8, VoxelType::INT16}) {
        PhantomParams p = core(0.25, 32);
        p.voxelType = type;
        p.noise = 20;
        const DenseImage image = makePhantom(p);
        const std::string file = dir.file("t_" + voxelTypeName(type) + ".nii");
        writeImage(file, image, true, type);
        // NIfTI-1: a 352-byte header, then the voxels at their size.
        const std::size_t bytes = type == VoxelType::UINT8 ? 1 : 2;
        EXPECT_EQ(std::filesystem::file_size(file), 352 + bytes * image.voxelCount());
        EXPECT_EQ(readImage(file).values, image.values) << voxelTypeName(type);
        const double middle = trabecularMiddleGrey(type);
        std::size_t bone = 0;
        for (float v : image.values) {
            ASSERT_EQ(v, std::nearbyint(v));
            bone += v > middle;
        }
        EXPECT_NEAR(double(bone), 0.25 * double(image.voxelCount()), 10);
    }
    // A value outside the type is refused naming the file, and nothing is written.
    DenseImage hot = makePhantom(core(0.2, 16));
    hot.values[3] = 300;
    const std::string file = dir.file("hot.nii");
    try {
        writeImage(file, hot, true, VoxelType::UINT8);
        FAIL() << "300 was written as uint8";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("hot.nii"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(TrabecularPhantom, RefusesWhatItCannotMake)
{
    // Rods thinner than a voxel: the bone falls apart, and the message says what to change.
    PhantomParams thin = core(0.02);
    thin.cellSize = 0.2;
    try {
        makePhantom(thin);
        FAIL() << "2% bone in 0.2 mm cells at 25 micron was made";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("pieces"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--bone-fraction"), std::string::npos) << e.what();
    }
    PhantomParams p = core(0.7);
    EXPECT_THROW(makePhantom(p), std::invalid_argument);
    p = core(0.2);
    p.cellSize = 0.05;  // under two voxels
    EXPECT_THROW(makePhantom(p), std::invalid_argument);
    p = core(0.2);
    p.radius = 1;
    EXPECT_THROW(makePhantom(p), std::invalid_argument);
    PhantomParams sphere;
    sphere.shape = PhantomShape::SPHERE;
    sphere.dims = {8, 8, 8};
    sphere.voxelType = VoxelType::UINT8;  // 1000 HU does not fit
    EXPECT_THROW(makePhantom(sphere), std::invalid_argument);
    sphere.voxelType = VoxelType::INT16;
    sphere.boneFraction = 0.2;
    EXPECT_THROW(makePhantom(sphere), std::invalid_argument);
    EXPECT_EQ(parsePhantomShape("trabecular"), PhantomShape::TRABECULAR);
    EXPECT_EQ(parseVoxelType("uint8"), VoxelType::UINT8);
    EXPECT_THROW(parseVoxelType("int32"), std::invalid_argument);
}

TEST(TrabecularPhantom, MeshesIntoOneValidSolid)
{
    const DenseImage image = makePhantom(core(0.2, 48));
    MeshParams params;
    params.iso = trabecularMiddleGrey(VoxelType::FLOAT32);
    const VolumeMesh mesh = meshAndImprove(denseToScan(image), params, ImproveParams{});
    const InvariantReport check = checkMeshInvariants(toCheckMesh(mesh), true);
    EXPECT_TRUE(check.ok()) << check.firstProblem;
    EXPECT_EQ(componentSizes(mesh).size(), 1u);
}

}  // namespace
}  // namespace vdbmesh::test
