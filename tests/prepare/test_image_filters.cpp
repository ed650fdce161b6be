// Field preparation on dense scans (image_filters.h): crop, resample and smooth keep the
// world geometry and the object; closing joins across a gap and opening cuts a thin bridge.
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/test_images.h"

#include "vdbmesh/mesh/mesh_components.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/image_filters.h"
#include "vdbmesh/prepare/label_map.h"
#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace vdbmesh::test {
namespace {

TEST(ImageFilters, CropKeepsEveryVoxelAtItsWorldPoint)
{
    DenseImage image = zeroImage(10, 9, 8);
    for (std::size_t i = 0; i < image.values.size(); ++i) image.values[i] = float(i);
    const DenseImage crop = cropImage(image, {2, 3, 1}, {7, 8, 5});
    ASSERT_EQ(crop.dims, (std::array<int, 3>{6, 6, 5}));
    EXPECT_EQ(crop.values[crop.index(1, 2, 3)], image.values[image.index(3, 5, 4)]);
    const auto a = crop.geometry.indexToWorld(1, 2, 3), b = image.geometry.indexToWorld(3, 5, 4);
    for (int x = 0; x < 3; ++x) EXPECT_DOUBLE_EQ(a[x], b[x]);
    std::array<int, 3> lo, hi;
    worldBoxToIndexBox(
        image, image.geometry.indexToWorld(2, 3, 1), image.geometry.indexToWorld(7, 8, 5), lo, hi);
    EXPECT_EQ(lo, (std::array<int, 3>{2, 3, 1}));
    EXPECT_EQ(hi, (std::array<int, 3>{7, 8, 5}));
    EXPECT_THROW(cropImage(image, {20, 20, 20}, {30, 30, 30}), std::invalid_argument);
}

TEST(ImageFilters, ResamplingKeepsTheObject)
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {40, 40, 40};
    p.spacing = {{0.5, 0.5, 0.5}};
    p.radius = 7.0;
    const DenseImage fine = makePhantom(p);
    const DenseImage coarse = resampleImage(fine, {1.0, 1.0, 1.0});
    EXPECT_EQ(coarse.dims, (std::array<int, 3>{20, 20, 20}));
    const auto a = coarse.geometry.indexToWorld(3, 4, 5), b = fine.geometry.indexToWorld(6, 8, 10);
    for (int x = 0; x < 3; ++x) EXPECT_NEAR(a[x], b[x], 1e-12);
    EXPECT_FLOAT_EQ(coarse.values[coarse.index(3, 4, 5)], fine.values[fine.index(6, 8, 10)]);
    MeshParams params;
    params.iso = 500;
    const double exact = 4.0 / 3.0 * M_PI * 343.0;
    for (const DenseImage* image : {&fine, &coarse}) {
        const VolumeMesh m = meshScan(denseToScan(*image), params);
        const CheckMesh check = toCheckMesh(m);
        EXPECT_NEAR(checkMeshInvariants(check, true).volume, exact, 0.03 * exact);
    }
}

TEST(ImageFilters, SmoothingLowersNoiseAndKeepsTheMean)
{
    DenseImage image = zeroImage(24, 24, 24);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(100.0f, 30.0f);
    for (auto& v : image.values) v = noise(rng);
    const DenseImage smooth = smoothImage(image, 1.5);
    auto stats = [](const DenseImage& im) {
        double s = 0, s2 = 0;
        for (float v : im.values) s += v, s2 += double(v) * v;
        const double n = double(im.values.size());
        return std::make_pair(s / n, std::sqrt(s2 / n - (s / n) * (s / n)));
    };
    EXPECT_NEAR(stats(smooth).first, stats(image).first, 1.0);
    EXPECT_LT(stats(smooth).second, 0.3 * stats(image).second);
}

TEST(ImageFilters, ClosingJoinsAndOpeningCuts)
{
    DenseImage image = zeroImage(30, 16, 16);
    std::vector<std::uint8_t> mask(image.voxelCount(), 0);
    auto box = [&](std::array<int, 3> lo, std::array<int, 3> hi) {
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i) mask[image.index(i, j, k)] = 1;
    };
    box({3, 3, 3}, {12, 12, 12});
    box({14, 3, 3}, {23, 12, 12});  // a one-voxel gap at x = 13
    const auto count = [&](const std::vector<std::uint8_t>& m) {
        return labelComponents(m, image.dims, 1, Connectivity::FACE_EDGE_18).sizes.size();
    };
    EXPECT_EQ(count(mask), 2u);
    const auto closed = closeOrOpenMask(image, mask, 1);
    EXPECT_EQ(count(closed), 1u);
    // A one-voxel-thin bridge is cut by opening.
    box({13, 7, 7}, {13, 7, 7});
    EXPECT_EQ(count(mask), 1u);
    EXPECT_EQ(count(closeOrOpenMask(image, mask, -1)), 2u);
    // Meshed through its signed distance, the closed mask is one valid solid.
    MeshParams params;
    params.iso = 0.0;
    params.mode = ElementMode::TET;
    const VolumeMesh m = meshScan(denseToScan(signedDistanceOfMask(image, closed)), params);
    EXPECT_EQ(componentSizes(m).size(), 1u);
}

}  // namespace
}  // namespace vdbmesh::test
