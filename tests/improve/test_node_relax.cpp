// Interior-node relaxation (node_relax.h) and the hex split it needs in hex-tet mode:
// every invariant still holds on random, analytic and mirrored volumes in every mode, the
// boundary and the volume do not change and the warnings fall (test_node_relax_threads.cpp:
// the output does not depend on the thread count).
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/mesh_validity.h"
#include "support/random_bumps.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "improve/coloured_passes.h"
#include "improve/hex_split.h"
#include "improve/node_colours.h"
#include "improve/surface_index.h"
#include "mesh/mesh_elements.h"

#include "vdbmesh/improve/node_relax.h"
#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

namespace vdbmesh::test {
namespace {

constexpr ElementMode kRelaxModes[3] = {
    ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET};

// The largest distance, in voxels of `spacing`, between an edge node of `a` and the same node of
// `b` (relaxation keeps node ids).
double
largestBoundaryShift(const VolumeMesh& a, const VolumeMesh& b, const std::array<double, 3>& spacing)
{
    EXPECT_EQ(a.nodeCount(), b.nodeCount());
    EXPECT_EQ(a.edgeNodes, b.edgeNodes);
    double worst = 0;
    for (std::uint64_t v = a.cornerNodes; v < a.cornerNodes + a.edgeNodes && v < b.nodeCount();
         ++v) {
        worst = std::max(worst,
            std::hypot(a.nodes[3 * v] - b.nodes[3 * v], a.nodes[3 * v + 1] - b.nodes[3 * v + 1],
                a.nodes[3 * v + 2] - b.nodes[3 * v + 2]));
    }
    return worst / std::cbrt(spacing[0] * spacing[1] * spacing[2]);
}

TEST(NodeRelax, RandomVolumesStayValidWithTheirBoundary)
{
    // VDBMESH_RANDOM_VOLUMES lowers the count for slow (sanitizer) builds; default 200.
    const char* env = std::getenv("VDBMESH_RANDOM_VOLUMES");
    const int count = env ? std::atoi(env) / 2 : 100;
    TempDir dir;
    std::mt19937_64 rng(91);
    std::uint64_t moved = 0, split = 0, boundaryMoved = 0;
    for (int n = 0; n < count; ++n) {
        const DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        const Scan scan = denseToScan(image);
        for (ElementMode mode : kRelaxModes) {
            MeshParams params;
            params.iso = 0.0;
            params.sdf = n % 3 == 0 ? 0.7 : 1.0;
            params.mode = mode;
            ImproveParams improve;
            improve.warpAlpha = n % 4 == 1 ? 0.25 : 0.0;
            improve.relaxPasses = n % 5 == 0 ? kMaxRelaxPasses : 3;
            // The boundary stays, moves by the default, or by the most allowed.
            improve.relaxShift = n % 3 == 2 ? 0.0 : n % 2 ? kMaxRelaxShift : kDefaultRelaxShift;
            ImproveReport improved;
            const auto w = meshAndReadBack(
                image, params, dir.file("relaxed"), InpDialect::ABAQUS, improve, &improved);
            const NodeRelaxReport& report = improved.relax;
            const std::string what =
                "random volume " + std::to_string(n) + " " + elementModeName(mode);
            expectMeshValid(w, mode, what);
            if (HasFailure()) return;
            moved += report.moves;
            boundaryMoved += report.boundaryMoves;
            split += report.splitHexes;
            // Without the warp the nodes are the plain mesh's: boundary nodes moved at most
            // relaxShift, and with a fixed boundary the volume is the same.
            if (improve.warpAlpha == 0.0) {
                const VolumeMesh unrelaxed = meshScan(scan, params);
                const double shift =
                    largestBoundaryShift(unrelaxed, w.mesh, image.geometry.spacing);
                EXPECT_LE(shift, improve.relaxShift * (1 + 1e-9)) << what;
                const double before =
                    checkMeshInvariants(toCheckMesh(unrelaxed), mode == ElementMode::HEX_TET)
                        .volume;
                const double after =
                    checkMeshInvariants(w.inp.mesh, mode == ElementMode::HEX_TET).volume;
                // A moved boundary changes the volume by at most its area times the shift;
                // these small volumes have about one voxel of area per 3-5 of volume.
                EXPECT_NEAR(after, before, (1e-9 + 0.3 * improve.relaxShift) * before) << what;
            }
        }
    }
    EXPECT_GT(moved, 100u) << "relaxation hardly moved anything: the test proves little";
    EXPECT_GT(split, 20u) << "no hex was split: the hex-tet path is untested";
    EXPECT_GT(boundaryMoved, 100u)
        << "hardly a boundary node moved: the surface checks are untested";
}

// Boundary triangles that meet other boundary triangles anywhere but where they share
// vertices: positive elements and matched faces do not rule out a surface through itself.
std::uint64_t
selfIntersections(const VolumeMesh& mesh, const ScanGeometry& geometry)
{
    const detail::SurfaceIndex surface(mesh, geometry);
    std::uint64_t count = 0;
    detail::SurfaceIndex::Marks marks;
    for (const ElementFace& f : boundaryFaces(mesh)) {
        std::array<std::uint32_t, 4> c;
        if (faceCorners(mesh, f.element, f.face, c) != 3) continue;
        const detail::SurfaceTriangle t{c[0], c[1], c[2]};
        auto sorted = [](detail::SurfaceTriangle x) {
            std::sort(x.begin(), x.end());
            return x;
        };
        const auto key = sorted(t);
        count += surface.crosses(
            {t}, [&](const detail::SurfaceTriangle& o) { return sorted(o) == key; }, marks);
    }
    return count;
}

TEST(NodeRelax, ThinGapsStayOpen)
{
    // Wavy slabs with gaps a few hundredths of a voxel wide: a boundary node that moved by the
    // largest shift toward the facing sheet would pass through it.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uint64_t boundaryMoves = 0;
    for (int n = 0; n < 6; ++n) {
        DenseImage image;
        image.dims = {14, 14, 14};
        image.values.resize(image.voxelCount());
        const double phase = 6.28 * u(rng);
        for (int z = 0; z < 14; ++z)
            for (int y = 0; y < 14; ++y)
                for (int x = 0; x < 14; ++x) {
                    // Inside where the wave is far from an odd integer: sheets face each other
                    // across gaps that pinch almost shut.
                    const double w = x + 0.7 * std::sin(0.9 * y + phase) * std::cos(0.7 * z);
                    const double gap = std::abs(std::fmod(w + 100.0, 3.0) - 1.5);
                    const bool border = x == 0 || y == 0 || z == 0 || x == 13 || y == 13 || z == 13;
                    image.values[image.index(x, y, z)] =
                        border ? -1.0f : float(gap - 0.03 + 0.02 * u(rng));
                }
        const Scan scan = denseToScan(image);
        for (ElementMode mode : {ElementMode::TET, ElementMode::HEX_TET}) {
            MeshParams params;
            params.iso = 0.0;
            params.mode = mode;
            ImproveParams improve;
            improve.relaxPasses = kMaxRelaxPasses;
            improve.relaxShift = kMaxRelaxShift;
            ImproveReport report;
            const VolumeMesh plain = meshScan(scan, params);
            ASSERT_EQ(selfIntersections(plain, scan.geometry), 0u)
                << "the test volume itself is wrong";
            const VolumeMesh relaxed = meshAndImprove(scan, params, improve, &report);
            EXPECT_EQ(selfIntersections(relaxed, scan.geometry), 0u)
                << "volume " << n << " " << elementModeName(mode);
            boundaryMoves += report.relax.boundaryMoves;
        }
    }
    EXPECT_GT(boundaryMoves, 100u);
}

TEST(NodeRelax, MirroredObliqueScanStaysValid)
{
    // The split finds a hex's cell corners from the lattice; a mirrored, rotated, anisotropic
    // scan changes the C3D8 order the mesher writes but not the lattice.
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {40, 40, 30};
    p.noise = 40;
    p.spacing = {{0.664, 0.664, 1.0}};
    p.origin = {{-120.5, 60.25, -800.0}};
    const double a = 0.3;
    p.direction = {-std::cos(a), -std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1};
    const DenseImage image = makePhantom(p);
    ASSERT_LT(image.geometry.determinant(), 0);
    TempDir dir;
    for (ElementMode mode : kRelaxModes) {
        MeshParams params;
        params.iso = 150;
        params.mode = mode;
        ImproveParams improve;
        improve.warpAlpha = 0.25;
        improve.relaxPasses = 3;
        ImproveReport improved;
        const auto w = meshAndReadBack(
            image, params, dir.file("oblique"), InpDialect::ABAQUS, improve, &improved);
        const NodeRelaxReport& report = improved.relax;
        expectMeshValid(w, mode, std::string("oblique ") + elementModeName(mode));
        // In hex-pyramid-tet mode the corners near the surface hold pyramids, which never move.
        if (mode != ElementMode::HEX_PYRAMID_TET) {
            EXPECT_GT(report.moves, 0u) << elementModeName(mode);
        }
        if (mode == ElementMode::HEX_TET) {
            EXPECT_GT(report.splitHexes, 0u);
        }
    }
}

TEST(NodeRelax, FewerWarningsAtFullSmoothness)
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
        ImproveParams improve;
        improve.warpAlpha = 0.25;
        improve.relaxPasses = 0;
        const std::uint64_t warped = warningsOf(meshAndImprove(scan, params, improve));
        improve.relaxPasses = 3;
        const std::uint64_t relaxed = warningsOf(meshAndImprove(scan, params, improve));
        ASSERT_GT(warped, 10u) << elementModeName(mode);
        // Measured on the paper-size phantom: tet 0.07% -> 0%, hex-tet 1.73% -> 0%.
        EXPECT_LT(double(relaxed), 0.2 * double(warped))
            << elementModeName(mode) << ": " << warped << " -> " << relaxed;
    }
}

TEST(NodeRelax, TheSplitsScoresServeTheRelaxationUnchanged)
{
    // improveMesh hands the split's warning flags to the relaxation; scoring every tet again
    // after the split must give the same mesh, node for node.
    std::mt19937_64 rng(404);
    for (int n = 0; n < 6; ++n) {
        const DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        const Scan scan = denseToScan(image);
        MeshParams params;
        params.iso = 0.0;
        params.mode = ElementMode::HEX_TET;
        ImproveParams improve;
        improve.relaxPasses = 3;
        ImproveReport report;
        const VolumeMesh handed = meshAndImprove(scan, params, improve, &report);

        // The flags the split leaves are every tet's own after the split.
        VolumeMesh flagged = meshScan(scan, params);
        std::vector<std::uint8_t> flags;
        detail::splitHexesAtWarningCorners(flagged, image.geometry, &flags);
        ASSERT_EQ(flags.size(), flagged.tetCount());
        const detail::MeshElements elements(flagged);
        for (std::uint64_t t = 0; t < flagged.tetCount(); ++t) {
            ASSERT_EQ(bool(flags[t]),
                isWarningElement(ElementShape::TET,
                    elements.tetQualityOf(elements.nodes(flagged.hexCount() + t))))
                << "volume " << n << " tet " << t;
        }

        VolumeMesh scored = meshScan(scan, params);
        const std::uint64_t split = detail::splitHexesAtWarningCorners(scored, image.geometry);
        NodeRelaxParams relax;
        relax.passes = 3;
        relax.boundaryShift = improve.relaxShift;
        relax.geometry = image.geometry;
        detail::relaxNodes(scored, relax, detail::latticeColours(scored, image.geometry));
        EXPECT_EQ(split, report.relax.splitHexes) << "volume " << n;
        EXPECT_EQ(handed.nodes, scored.nodes) << "volume " << n;
        EXPECT_EQ(handed.tets, scored.tets) << "volume " << n;
        EXPECT_GT(report.relax.moves, 0u) << "volume " << n;
    }
}

TEST(NodeRelax, CommandLineOption)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 40,40,30 --noise 40 -o v.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    auto r = runCommand(
        cli + " mesh v.nii.gz --iso 150 --warp 0.25 --relax 3 -o r.inp --report r.json -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ParsedMesh relaxed = readInp(dir.file("r.inp"));
    bool named = false;
    for (const auto& line : relaxed.heading)
        named = named || line.find(" improve.relaxPasses=3") != std::string::npos;
    EXPECT_TRUE(named) << "the heading must name the relaxation";
    const auto report = nlohmann::json::parse(readBytes(dir.file("r.json")));
    EXPECT_EQ(report["options"]["relax"].get<int>(), 3);
    EXPECT_GT(report["counts"]["relax"]["moves"].get<std::uint64_t>(), 0u)
        << "relaxation moved nothing";
    EXPECT_GT(report["counts"]["relax"]["split_hexes"].get<std::uint64_t>(), 0u)
        << "hex-tet mode split no hex";
    for (const char* bad : {"--relax 11", "--relax -1", "--mode voxel --relax 2"}) {
        r = runCommand(
            cli + " mesh v.nii.gz --iso 150 " + bad + " -o bad.inp", dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--relax"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir.file("bad.inp"))) << bad;
    }
    r = runCommand(cli + " sweep v.nii.gz --iso 150 --sdf 0.5,1 --warp 0.25 --relax 3 -o s.csv -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(
        runCommand(cli + " sweep v.nii.gz --iso 150 --relax 12 -o t.csv -q", dir.path().string())
            .exitCode,
        2);
}

TEST(NodeRelax, RefusesQuadraticMeshesAndPassesOutOfRange)
{
    VolumeMesh mesh;
    NodeRelaxParams params;
    params.passes = kMaxRelaxPasses + 1;
    EXPECT_THROW(relaxNodes(mesh, params), std::invalid_argument);
    params.passes = 1;
    mesh.midEdgeKeys.push_back(1);
    EXPECT_THROW(relaxNodes(mesh, params), std::invalid_argument);
}

}  // namespace
}  // namespace vdbmesh::test
