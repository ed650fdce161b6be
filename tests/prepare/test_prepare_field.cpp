// Clean-up before meshing: components with the mesh's own connectivity, islands (the rule in
// voxels at any voxel size), cavities, seeds, on synthetic volumes, the shared micro-CT
// octant and the shared L3 scan.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"
#include "support/test_images.h"

#include "vdbmesh/mesh/mesh_components.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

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

// A 6^3 block, a 3^3 island and five single voxels, at `spacing` mm.
DenseImage
blockWithSingleVoxels(double spacing)
{
    DenseImage image;
    image.dims = {20, 20, 20};
    image.geometry.spacing = {spacing, spacing, spacing};
    image.values.assign(image.voxelCount(), -1000.0f);
    for (int k = 2; k < 8; ++k)
        for (int j = 2; j < 8; ++j)
            for (int i = 2; i < 8; ++i) image.values[image.index(i, j, k)] = 1000.0f;
    for (int k = 12; k < 15; ++k)
        for (int j = 12; j < 15; ++j)
            for (int i = 12; i < 15; ++i) image.values[image.index(i, j, k)] = 1000.0f;
    for (int n = 0; n < 5; ++n) image.values[image.index(17, 3 * n + 2, 17)] = 1000.0f;
    return image;
}

TEST(PrepareField, IslandRuleIsTheSameAtAnyVoxelSize)
{
    // From micro-CT to clinical CT: the single voxels go, the 27-voxel island stays. A volume
    // in mm^3 would keep single 3 mm voxels (27 mm^3 each) and drop everything at 20 micron.
    for (double spacing : {0.0195, 1.0, 3.0}) {
        DenseImage image = blockWithSingleVoxels(spacing);
        PrepareParams params;
        params.iso = 200;
        const PrepareReport r = prepareField(image, params);
        EXPECT_EQ(r.components.size(), 7u) << spacing;
        EXPECT_EQ(r.removedComponents, 5u) << spacing;
        EXPECT_EQ(r.removedVoxels, 5u) << spacing;
        EXPECT_EQ(r.islandMinimumVoxels, 8u) << spacing;
        EXPECT_EQ(image.values[image.index(17, 2, 17)], -1000.0f);
        EXPECT_EQ(image.values[image.index(13, 13, 13)], 1000.0f);
    }
    // The fraction of the largest takes over on a big body; a volume given replaces the rule.
    PrepareParams params;
    params.iso = 200;
    params.islandFraction = 0.2;  // of 216 voxels: 44 > 27
    DenseImage image = blockWithSingleVoxels(1.0);
    EXPECT_EQ(prepareField(image, params).removedComponents, 6u);
    params.minVolumeMm3 = 0;
    image = blockWithSingleVoxels(1.0);
    EXPECT_EQ(prepareField(image, params).removedComponents, 0u);
    EXPECT_EQ(islandMinimumVoxels(params, 1.0, 216), 0u);
    params.minVolumeMm3 = 27;  // exactly the island: kept, as its volume is not below
    EXPECT_EQ(islandMinimumVoxels(params, 1.0, 216), 27u);
    EXPECT_EQ(islandMinimumVoxels(params, 0.1 * 0.1 * 0.1, 216), 27000u);
}

// The shared micro-CT octant (1.95 mm, 20 micron voxels): the default keeps its bone, and
// drops no component holding 0.1% of it.
TEST(PrepareField, MicroCtOctantKeepsItsBone)
{
    VDBMESH_REQUIRE_SHARED(octant, "lhdl-trabecular-octant/octant_derived.nii.gz");
    DenseImage image = readImage(octant);
    PrepareParams params;
    params.iso = 63;
    const PrepareReport r = prepareField(image, params);
    std::uint64_t bone = 0;
    for (const auto& c : r.components) bone += c.voxels;
    ASSERT_GT(r.components.size(), 1u);
    EXPECT_LT(r.removedComponents, r.components.size()) << "everything was removed";
    for (const auto& c : r.components) {
        if (c.voxels < r.islandMinimumVoxels) {
            EXPECT_LT(double(c.voxels), 0.001 * double(bone));
        }
    }
    EXPECT_LT(r.removedVoxels, bone / 500) << "the islands together hold 0.15% of the bone";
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

void
fillBox(DenseImage& image, std::array<int, 3> lo, std::array<int, 3> hi, float v)
{
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i) image.values[image.index(i, j, k)] = v;
}

TEST(PrepareSteps, HysteresisGrowsOnlyFromBrightBone)
{
    DenseImage image = zeroImage(30, 20, 20);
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

}  // namespace
}  // namespace vdbmesh::test
