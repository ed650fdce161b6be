// The corner warp (corner_warp.h): every invariant still holds on random and analytic volumes
// in every mode, the boundary nodes stay where SDF 1 put them, the warnings at SDF 1 fall, and
// the surface self-intersection test that guards the moves is right on hand-made triangles.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/mesh_validity.h"
#include "support/random_bumps.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "improve/surface_index.h"

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>

namespace vdbmesh::test {
namespace {

constexpr ElementMode kWarpModes[3] = {
    ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET};

// The warp alone: no relaxation after it.
ImproveParams
warpOnly(double alpha)
{
    ImproveParams improve;
    improve.warpAlpha = alpha;
    improve.relaxPasses = 0;
    return improve;
}

TEST(CornerWarp, RandomVolumesStayValid)
{
    // VDBMESH_RANDOM_VOLUMES lowers the count for slow (sanitizer) builds; default 200.
    const char* env = std::getenv("VDBMESH_RANDOM_VOLUMES");
    const int count = env ? std::atoi(env) / 2 : 100;
    TempDir dir;
    std::mt19937_64 rng(77);
    std::uint64_t moves = 0;
    for (int n = 0; n < count; ++n) {
        // Every other volume is integer-valued, with voxels exactly at the isovalue.
        const DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        for (ElementMode mode : kWarpModes) {
            MeshParams params;
            params.iso = 0.0;
            params.sdf = n % 3 == 0 ? 0.7 : 1.0;
            params.mode = mode;
            const auto w = meshAndReadBack(image, params, dir.file("warped"), InpDialect::ABAQUS,
                warpOnly(n % 4 == 0 ? kMaxWarpAlpha : 0.25));
            expectMeshValid(
                w, mode, "random volume " + std::to_string(n) + " " + elementModeName(mode));
            if (HasFailure()) return;
            const VolumeMesh unwarped = meshScan(denseToScan(image), params);
            moves += unwarped.nodeCount() - w.mesh.nodeCount();
        }
    }
    EXPECT_GT(moves, 100u) << "the warp hardly moved anything: the test proves little";
}

TEST(CornerWarp, AnalyticShapesStayValidAndKeepTheirVolume)
{
    TempDir dir;
    for (auto s : {PhantomShape::SPHERE, PhantomShape::TORUS, PhantomShape::VERTEBRA}) {
        PhantomParams p;
        p.shape = s;
        p.dims = {36, 36, 36};
        if (s == PhantomShape::VERTEBRA) p.noise = 40;
        const DenseImage image = makePhantom(p);
        for (ElementMode mode : kWarpModes) {
            MeshParams params;
            params.iso = s == PhantomShape::VERTEBRA ? 150 : 500;
            params.mode = mode;
            const auto w = meshAndReadBack(
                image, params, dir.file("shape"), InpDialect::ABAQUS, warpOnly(0.25));
            const std::string what =
                "shape " + std::to_string(int(s)) + " " + elementModeName(mode);
            expectMeshValid(w, mode, what);
            const VolumeMesh unwarped = meshScan(denseToScan(image), params);
            const InvariantReport before =
                checkMeshInvariants(toCheckMesh(unwarped), mode == ElementMode::HEX_TET);
            const InvariantReport after =
                checkMeshInvariants(w.inp.mesh, mode == ElementMode::HEX_TET);
            EXPECT_NEAR(after.volume, before.volume, 0.01 * before.volume) << what;
            EXPECT_EQ(after.boundaryShells, before.boundaryShells) << what;
        }
    }
}

TEST(CornerWarp, BoundaryNodesStayWhereSdfOnePutThem)
{
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {48, 48, 40};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    MeshParams params;
    params.iso = 150;
    params.mode = ElementMode::TET;
    const VolumeMesh unwarped = meshScan(scan, params);
    const VolumeMesh warped = meshAndImprove(scan, params, warpOnly(0.25));
    ASSERT_LT(warped.edgeNodes, unwarped.edgeNodes);
    std::vector<std::array<double, 3>> surface;
    for (std::uint64_t v = unwarped.cornerNodes; v < unwarped.cornerNodes + unwarped.edgeNodes;
         ++v) {
        surface.push_back(
            {unwarped.nodes[3 * v], unwarped.nodes[3 * v + 1], unwarped.nodes[3 * v + 2]});
    }
    std::sort(surface.begin(), surface.end());
    for (std::uint64_t v = warped.cornerNodes; v < warped.cornerNodes + warped.edgeNodes; ++v) {
        const std::array<double, 3> x{
            warped.nodes[3 * v], warped.nodes[3 * v + 1], warped.nodes[3 * v + 2]};
        ASSERT_TRUE(std::binary_search(surface.begin(), surface.end(), x))
            << "surface node " << v << " moved";
    }
    // The corner nodes that stay are lattice points that were there before.
    std::vector<std::array<double, 3>> lattice;
    for (std::uint64_t v = 0; v < unwarped.cornerNodes; ++v)
        lattice.push_back(
            {unwarped.nodes[3 * v], unwarped.nodes[3 * v + 1], unwarped.nodes[3 * v + 2]});
    std::sort(lattice.begin(), lattice.end());
    for (std::uint64_t v = 0; v < warped.cornerNodes; ++v) {
        ASSERT_TRUE(std::binary_search(lattice.begin(), lattice.end(),
            std::array<double, 3>{
                warped.nodes[3 * v], warped.nodes[3 * v + 1], warped.nodes[3 * v + 2]}));
    }
}

TEST(CornerWarp, FewerWarningsAtFullSmoothness)
{
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {64, 64, 40};
    p.spacing = {{0.664, 0.664, 1.0}};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    for (ElementMode mode : {ElementMode::TET, ElementMode::HEX_TET}) {
        MeshParams params;
        params.iso = 150;
        params.mode = mode;
        const std::uint64_t before = warningsOf(meshScan(scan, params));
        const VolumeMesh warped = meshAndImprove(scan, params, warpOnly(0.25));
        const std::uint64_t after = warningsOf(warped);
        ASSERT_GT(before, 50u) << elementModeName(mode);
        // Measured: tet 5x fewer or better; hex-tet, whose hex corners never move, 1.3x.
        EXPECT_LT(double(after), (mode == ElementMode::TET ? 0.2 : 0.8) * double(before))
            << elementModeName(mode) << ": " << before << " -> " << after;
    }
}

TEST(CornerWarp, OutputIsByteIdenticalForAnyThreadCount)
{
    TempDir dir;
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {64, 64, 64};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    MeshParams params;
    params.iso = 150;
    params.mode = ElementMode::TET;
    expectSameBytesForAnyThreadCount(scan, params, warpOnly(0.25), dir.path().string(), "warp");
}

TEST(CornerWarp, CommandLineOption)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 40,40,30 --noise 40 -o v.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    auto r = runCommand(
        cli + " mesh v.nii.gz --iso 150 --mode tet --warp 0.25 -o w.inp --report w.json -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ParsedMesh warped = readInp(dir.file("w.inp"));
    bool named = false;
    for (const auto& line : warped.heading)
        named = named || line.find(" improve.warpAlpha=0.25") != std::string::npos;
    EXPECT_TRUE(named) << "the heading must name the warp";
    const auto report = nlohmann::json::parse(readBytes(dir.file("w.json")));
    EXPECT_EQ(report["options"]["warp"].get<double>(), 0.25);
    EXPECT_GT(report["counts"]["warp"]["moves"].get<std::uint64_t>(), 0u)
        << "the warp moved nothing";
    ASSERT_EQ(
        runCommand(cli + " mesh v.nii.gz --iso 150 --mode tet -o p.inp -q", dir.path().string())
            .exitCode,
        0);
    EXPECT_LT(warped.mesh.nodes.size(), readInp(dir.file("p.inp")).mesh.nodes.size());
    for (const char* bad : {"--warp 0.7", "--warp -1", "--mode voxel --warp 0.2"}) {
        r = runCommand(
            cli + " mesh v.nii.gz --iso 150 " + bad + " -o bad.inp", dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--warp"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir.file("bad.inp"))) << bad;
    }
    r = runCommand(cli + " sweep v.nii.gz --iso 150 --sdf 0.5,1 --mode tet --warp 0.25 -o s.csv -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(
        runCommand(cli + " sweep v.nii.gz --iso 150 --warp 0.9 -o t.csv -q", dir.path().string())
            .exitCode,
        2);
}

TEST(CornerWarp, RefusesQuadraticMeshesAndAlphaOutOfRange)
{
    VolumeMesh mesh;
    CornerWarpParams params;
    params.alpha = 0.6;
    EXPECT_THROW(warpCornersOntoSurface(mesh, params), std::invalid_argument);
    params.alpha = 0.25;
    mesh.midEdgeKeys.push_back(1);
    EXPECT_THROW(warpCornersOntoSurface(mesh, params), std::invalid_argument);
}

// Triangles over a fixed set of points, for the self-intersection test.
struct TrianglePoints
{
    std::vector<std::array<double, 3>> at;
    bool meet(detail::SurfaceTriangle a, detail::SurfaceTriangle b) const
    {
        return detail::trianglesMeet(a, b, [this](std::uint32_t v) { return at[v]; });
    }
};

TEST(CornerWarp, TriangleMeetingTestOnHandMadeCases)
{
    TrianglePoints t;
    t.at = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0},         // 0-2: a triangle in z = 0
        {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 1},    // 3-5: pierces it
        {0, 0, 1}, {2, 0, 1}, {0, 2, 1},             // 6-8: above it, parallel
        {-1, -1, 0}, {-2, 0, 0},                     // 9-10: beside vertex 0, in its plane
        {1, 1, 0}, {1, 0.2, 0},                      // 11-12: inside it, in its plane
        {0, 0, 2}, {0, 0, 3}, {3, 0, 0}, {4, 0, 0},  // 13-16: collinear pieces on the axes
        {2, 2, 0}};                                  // 17: across its edge 1-2, in its plane
    EXPECT_TRUE(t.meet({0, 1, 2}, {3, 4, 5}));       // one pierces the other
    EXPECT_FALSE(t.meet({0, 1, 2}, {6, 7, 8}));      // parallel planes
    EXPECT_FALSE(t.meet({0, 1, 2}, {0, 9, 10}));     // one shared vertex, coplanar, apart
    EXPECT_TRUE(t.meet({0, 1, 2}, {0, 11, 12}));     // one shared vertex, coplanar, overlapping
    EXPECT_FALSE(t.meet({0, 1, 2}, {1, 2, 17}));     // shared edge, opposite sides
    EXPECT_TRUE(t.meet({0, 1, 2}, {1, 2, 12}));      // shared edge, folded onto it
    EXPECT_FALSE(t.meet({0, 1, 2}, {1, 2, 4}));      // shared edge, bent up
    // Collinear edges that do not overlap (a false alarm found on the phantom's flat faces).
    EXPECT_FALSE(t.meet({0, 6, 15}, {13, 14, 16}));
    EXPECT_TRUE(t.meet({0, 1, 2}, {0, 1, 2}));  // the same triangle
}

}  // namespace
}  // namespace vdbmesh::test
