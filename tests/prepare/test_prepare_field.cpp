// Clean-up before meshing: components with the mesh's own connectivity, islands, cavities,
// seeds, on synthetic volumes and on the shared L3 scan.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/mesh/mesh_components.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/image_filters.h"
#include "vdbmesh/prepare/label_map.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

namespace vdbmesh::test {
namespace {

// A 16^3 solid block with a 4^3 cavity inside, plus a 1-voxel and a 2-voxel island.
DenseImage
blockWithCavityAndIslands()
{
    DenseImage image;
    image.dims = {30, 24, 24};
    image.values.assign(image.voxelCount(), 0.0f);
    for (int k = 4; k < 20; ++k)
        for (int j = 4; j < 20; ++j)
            for (int i = 4; i < 20; ++i) image.values[image.index(i, j, k)] = 1000.0f;
    for (int k = 10; k < 14; ++k)
        for (int j = 10; j < 14; ++j)
            for (int i = 10; i < 14; ++i) image.values[image.index(i, j, k)] = 0.0f;
    image.values[image.index(25, 5, 5)] = 1000.0f;
    image.values[image.index(25, 15, 15)] = 1000.0f;
    image.values[image.index(26, 15, 15)] = 1000.0f;
    return image;
}

std::size_t
meshComponents(const DenseImage& image, double iso, std::size_t* shells = nullptr)
{
    MeshParams params;
    params.iso = iso;
    params.mode = ElementMode::TET;
    const VolumeMesh mesh = meshScan(denseToScan(image), params);
    if (shells) *shells = checkMeshInvariants(toCheckMesh(mesh), false).boundaryShells;
    return componentSizes(mesh).size();
}

TEST(PrepareField, ComponentsUseTheMeshConnectivity)
{
    // Two voxels sharing an edge are one component, two sharing only a corner are two: the
    // same as the mesh, whose cells join inside corners across face diagonals only.
    for (bool edgeNeighbours : {true, false}) {
        DenseImage image;
        image.dims = {6, 6, 6};
        image.values.assign(image.voxelCount(), 0.0f);
        image.values[image.index(2, 2, 2)] = 10;
        image.values[image.index(3, 3, edgeNeighbours ? 2 : 3)] = 10;
        std::vector<std::uint8_t> mask(image.values.size());
        for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.values[i] >= 5;
        const auto labels = labelComponents(mask, image.dims, 1, Connectivity::FACE_EDGE_18);
        EXPECT_EQ(labels.sizes.size(), edgeNeighbours ? 1u : 2u);
        EXPECT_EQ(meshComponents(image, 5), labels.sizes.size());
    }
}

TEST(PrepareField, IslandsAndCavitiesAreFoundRemovedAndFilled)
{
    DenseImage image = blockWithCavityAndIslands();
    std::size_t shells = 0;
    EXPECT_EQ(meshComponents(image, 500, &shells), 3u);
    EXPECT_EQ(shells, 4u) << "block outside, cavity, two islands";

    PrepareParams params;
    params.iso = 500;
    params.minVolumeMm3 = 0;                                 // every component, however small
    const PrepareReport seen = prepareField(image, params);  // analysis only
    ASSERT_EQ(seen.components.size(), 3u);
    EXPECT_EQ(seen.components[0].voxels, 16u * 16 * 16 - 64);
    EXPECT_EQ(seen.components[2].voxels, 1u);
    ASSERT_EQ(seen.cavities.size(), 1u);
    EXPECT_EQ(seen.cavities[0].voxels, 64u);
    EXPECT_EQ(seen.removedComponents, 0u);

    params.minVolumeMm3 = 1.5;  // drops the 1-voxel island only
    DenseImage small = blockWithCavityAndIslands();
    EXPECT_EQ(prepareField(small, params).removedComponents, 1u);
    EXPECT_EQ(meshComponents(small, 500), 2u);

    params.keepLargest = true;
    params.fillCavities = true;
    const PrepareReport done = prepareField(image, params);
    EXPECT_EQ(done.removedComponents, 2u);
    EXPECT_EQ(done.filledCavities, 1u);
    EXPECT_EQ(done.filledVoxels, 64u);
    EXPECT_EQ(meshComponents(image, 500, &shells), 1u);
    EXPECT_EQ(shells, 1u) << "no internal boundary shell after filling";
}

TEST(PrepareField, SeedsKeepTheirComponents)
{
    DenseImage image = blockWithCavityAndIslands();
    PrepareParams params;
    params.minVolumeMm3 = 0;  // every component, however small
    params.iso = 500;
    params.seeds = {image.geometry.indexToWorld(25, 5, 5)};
    prepareField(image, params);
    EXPECT_EQ(meshComponents(image, 500), 1u);
    params.seeds = {image.geometry.indexToWorld(12, 12, 12)};  // in the cavity
    EXPECT_THROW(prepareField(image, params), std::invalid_argument);
}

TEST(PrepareField, SharedL3ScanBecomesOneSolid)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    TempDir dir;
    const std::string cli = cliPath();
    auto r = runCommand(
        cli + " mesh '" + ct + "' --iso 200 --min-volume 0 -o raw.inp --report raw.json -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream rawIn(dir.file("raw.json"));
    const auto raw = nlohmann::json::parse(rawIn);
    EXPECT_GT(raw["prepare"]["components"].get<int>(), 1) << "a threshold alone leaves islands";
    EXPECT_GT(raw["prepare"]["cavities"].get<int>(), 0) << "and cavities";
    EXPECT_FALSE(raw["prepare"]["largest_cavities"].empty());
    EXPECT_EQ(raw["prepare"]["components"], raw["counts"]["components"])
        << "analysis and mesh agree";

    r = runCommand(cli + " mesh '" + ct +
            "' --iso 200 --largest --fill-cavities --mode tet -o clean.inp --report clean.json -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream cleanIn(dir.file("clean.json"));
    const auto clean = nlohmann::json::parse(cleanIn);
    EXPECT_EQ(clean["counts"]["components"].get<int>(), 1);
    const InvariantReport check = checkMeshInvariants(readInp(dir.file("clean.inp")).mesh, false);
    EXPECT_TRUE(check.ok()) << check.firstProblem;
    EXPECT_EQ(check.boundaryShells, 1u) << "no internal boundary shell";
}

}  // namespace
}  // namespace vdbmesh::test

namespace vdbmesh::test {
namespace {

DenseImage
zeros(int nx, int ny, int nz)
{
    DenseImage image;
    image.dims = {nx, ny, nz};
    image.geometry.spacing = {0.5, 0.75, 1.0};
    image.geometry.origin = {-3, 4, -800};
    image.values.assign(image.voxelCount(), 0.0f);
    return image;
}

void
fillBox(DenseImage& image, std::array<int, 3> lo, std::array<int, 3> hi, float v)
{
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i) image.values[image.index(i, j, k)] = v;
}

TEST(PrepareSteps, CropKeepsEveryVoxelAtItsWorldPoint)
{
    DenseImage image = zeros(10, 9, 8);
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

TEST(PrepareSteps, ResamplingKeepsTheObject)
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

TEST(PrepareSteps, SmoothingLowersNoiseAndKeepsTheMean)
{
    DenseImage image = zeros(24, 24, 24);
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

TEST(PrepareSteps, HysteresisGrowsOnlyFromBrightBone)
{
    DenseImage image = zeros(30, 20, 20);
    fillBox(image, {2, 2, 2}, {8, 17, 17}, 900);    // bright bone
    fillBox(image, {9, 2, 2}, {12, 17, 17}, 300);   // dimmer bone continuing it
    fillBox(image, {20, 2, 2}, {26, 17, 17}, 300);  // a dim blob on its own
    PrepareParams params;
    params.minVolumeMm3 = 0;  // every component, however small
    params.iso = 500;
    params.hysteresisLow = 250;
    const PrepareReport r = prepareField(image, params);
    EXPECT_EQ(r.grownVoxels, 4u * 16 * 16);
    EXPECT_EQ(image.values[image.index(10, 5, 5)], 500.0f);
    EXPECT_EQ(image.values[image.index(22, 5, 5)], 300.0f);
    EXPECT_EQ(r.components.size(), 1u);
}

TEST(PrepareSteps, ClosingJoinsAndOpeningCuts)
{
    DenseImage image = zeros(30, 16, 16);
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
