// The mesher over sparse grids, checked on the files it writes: positive elements, conformity,
// closed boundaries of edge nodes, accuracy on analytic shapes, exact world coordinates, and
// byte-identical output for any thread count.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/mesh_validity.h"
#include "support/temp_dir.h"

#include "mesher/mesher_kernels.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <bitset>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

namespace vdbmesh::test {
namespace {

constexpr ElementMode kModes[4] = {
    ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET, ElementMode::VOXEL};
constexpr double kSdfs[4] = {0.0, 0.2, 0.5, 1.0};

PhantomParams
shape(PhantomShape s, int n)
{
    PhantomParams p;
    p.shape = s;
    p.dims = {n, n, n};
    return p;
}

TEST(MeshScan, OneInsideVoxelGivesEightCornerTets)
{
    DenseImage image;
    image.dims = {9, 9, 9};
    image.values.assign(image.voxelCount(), 0.0f);
    image.values[image.index(4, 4, 4)] = 10.0f;
    const Scan scan = denseToScan(image);
    MeshParams params;
    params.iso = 5.0;
    const VolumeMesh m = meshScan(scan, params);
    EXPECT_EQ(m.cornerNodes, 1u);
    EXPECT_EQ(m.edgeNodes, 6u);
    EXPECT_EQ(m.tetCount(), 8u);
    EXPECT_EQ(m.hexCount(), 0u);
    params.mode = ElementMode::VOXEL;
    const VolumeMesh v = meshScan(scan, params);
    EXPECT_EQ(v.hexCount(), 1u);
    EXPECT_EQ(v.nodeCount(), 8u);
}

TEST(MeshScan, ActiveTilesAreMeshed)
{
    const Scan empty = denseToScan([] {
        DenseImage i;
        i.dims = {40, 40, 40};
        i.values.assign(i.voxelCount(), 0.0f);
        return i;
    }());
    Scan scan = empty;
    scan.grid = empty.grid->deepCopy();
    scan.grid->tree().fill(
        openvdb::CoordBBox(openvdb::Coord(8), openvdb::Coord(23)), 1000.0f, true);
    ASSERT_EQ(scan.grid->tree().leafCount(), 0u) << "the fixture should be tiles only";
    ASSERT_GT(scan.grid->tree().activeTileCount(), 0u);
    for (ElementMode mode : kModes) {
        MeshParams params;
        params.iso = 500;
        params.mode = mode;
        const VolumeMesh m = meshScan(scan, params);
        if (mode == ElementMode::VOXEL) {
            EXPECT_EQ(m.hexCount(), 16u * 16 * 16);
        } else if (mode == ElementMode::TET) {
            EXPECT_EQ(m.hexCount(), 0u);
            EXPECT_GE(m.tetCount(), 6u * 15 * 15 * 15);
        } else {
            EXPECT_EQ(m.hexCount(), 15u * 15 * 15) << elementModeName(mode);
        }
        // Lattice nodes: the tile's voxels; in voxel mode the dual lattice around them.
        EXPECT_EQ(m.cornerNodes, mode == ElementMode::VOXEL ? 17u * 17 * 17 : 16u * 16 * 16);
    }
}

TEST(MeshScan, AnalyticShapesInEveryModeAndSdf)
{
    TempDir dir;
    for (auto s : {PhantomShape::SPHERE, PhantomShape::TORUS, PhantomShape::CYLINDER,
             PhantomShape::VERTEBRA}) {
        const bool bone = s == PhantomShape::VERTEBRA;
        const DenseImage image = makePhantom(shape(s, bone ? 40 : 28));
        for (ElementMode mode : kModes) {
            for (double sdf : kSdfs) {
                MeshParams params;
                params.iso = bone ? 150 : 500;
                params.sdf = sdf;
                params.mode = mode;
                const auto w = meshAndReadBack(image, params, dir.file("shape"));
                ASSERT_GT(w.inp.mesh.elements.size(), 100u);
                expectMeshValid(w, mode,
                    "shape " + std::to_string(int(s)) + " " + elementModeName(mode) + " sdf " +
                        std::to_string(sdf));
            }
        }
    }
}

TEST(MeshScan, RandomIntegerVolumesWithTies)
{
    // VDBMESH_RANDOM_VOLUMES lowers the count for slow (sanitizer) builds; default 200.
    const char* env = std::getenv("VDBMESH_RANDOM_VOLUMES");
    const int count = env ? std::atoi(env) : 200;
    TempDir dir;
    std::mt19937_64 rng(2026);
    for (int n = 0; n < count; ++n) {
        DenseImage image;
        const int base = 12 + int(rng() % 13);
        image.dims = {base, 12 + int(rng() % 13), 12 + int(rng() % 13)};
        image.values.resize(image.voxelCount());
        // Integer values around the isovalue, smoothed a little so components are not all
        // single voxels; many voxels equal the isovalue exactly.
        const int spread = 2 + int(rng() % 4);
        for (auto& v : image.values) v = float(int(rng() % (2 * spread + 1)) - spread);
        for (ElementMode mode : kModes) {
            MeshParams params;
            params.iso = 0.0;
            params.sdf = kSdfs[n % 4];
            params.mode = mode;
            const auto w = meshAndReadBack(image, params, dir.file("random"));
            expectMeshValid(
                w, mode, "random volume " + std::to_string(n) + " " + elementModeName(mode));
            if (HasFailure()) return;
        }
    }
}

// A mirrored, rotated, anisotropic scan far from the origin.
DenseImage
obliqueSphere()
{
    PhantomParams p = shape(PhantomShape::SPHERE, 32);
    p.spacing = {{0.664, 0.664, 1.0}};
    p.radius = 9.0;
    p.origin = {{-120.5, 60.25, -800.0}};
    const double a = 0.3;  // rotation about z, then x mirrored
    p.direction = {-std::cos(a), -std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1};
    return makePhantom(p);
}

TEST(MeshScan, ObliqueMirroredScanNodesAreItkPhysicalPoints)
{
    TempDir dir;
    const std::string path = dir.file("oblique.nii.gz");
    writeImage(path, obliqueSphere());
    const DenseImage image = readImage(path);
    ASSERT_LT(image.geometry.determinant(), 0);

    using ItkImage = itk::Image<float, 3>;
    auto reader = itk::ImageFileReader<ItkImage>::New();
    reader->SetFileName(path);
    reader->Update();
    const ItkImage* itkImage = reader->GetOutput();

    for (ElementMode mode : kModes) {
        MeshParams params;
        params.iso = 500;
        params.mode = mode;
        const auto w = meshAndReadBack(image, params, dir.file("oblique"));
        expectMeshValid(w, mode, std::string("oblique ") + elementModeName(mode));
        // Lattice nodes (all of them in voxel mode, which sits half a voxel off) against ITK.
        const double half = mode == ElementMode::VOXEL ? 0.5 : 0.0;
        double worst = 0;
        for (std::uint64_t n = 0; n < w.mesh.cornerNodes; ++n) {
            const auto& p = w.inp.mesh.nodes[n];
            ItkImage::PointType point;
            point[0] = p[0], point[1] = p[1], point[2] = p[2];
            itk::ContinuousIndex<double, 3> ci;
            itkImage->TransformPhysicalPointToContinuousIndex(point, ci);
            itk::ContinuousIndex<double, 3> lattice;
            for (int a = 0; a < 3; ++a) lattice[a] = std::round(ci[a] + half) - half;
            ItkImage::PointType expected;
            itkImage->TransformContinuousIndexToPhysicalPoint(lattice, expected);
            for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(expected[a] - p[a]));
        }
        EXPECT_LT(worst, 1e-9) << elementModeName(mode);
    }
}

// Volume of the parsed mesh and the worst distance of its SURFACE nodes from the sphere.
std::pair<double, double>
sphereErrors(double spacing, int dims, double radius, const TempDir& dir)
{
    PhantomParams p = shape(PhantomShape::SPHERE, dims);
    p.spacing = {{spacing, spacing, spacing}};
    p.radius = radius;
    MeshParams params;
    params.iso = 500;
    params.sdf = 1.0;
    const auto w = meshAndReadBack(makePhantom(p), params, dir.file("sphere"));
    const InvariantReport r = checkMeshInvariants(w.inp.mesh, true);
    EXPECT_TRUE(r.ok()) << r.firstProblem;
    double worst = 0;
    for (int n : w.inp.surfaceNodes) {
        const auto& q = w.inp.mesh.nodes[std::size_t(n)];
        worst =
            std::max(worst, std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - radius));
    }
    const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
    return {std::abs(r.volume - exact) / exact, worst / spacing};
}

TEST(MeshScan, SphereIsAccurateAndConvergesAtSecondOrder)
{
    TempDir dir;
    const auto [coarseVolume, coarseDistance] = sphereErrors(1.0, 48, 20.0, dir);
    EXPECT_LT(coarseDistance, 0.05) << "boundary nodes, in voxels";
    EXPECT_LT(coarseVolume, 0.005);
    const auto [fineVolume, fineDistance] = sphereErrors(0.5, 96, 20.0, dir);
    const double ratio = coarseVolume / fineVolume;
    EXPECT_GT(ratio, 3.0) << coarseVolume << " -> " << fineVolume;
    EXPECT_LT(ratio, 5.0) << coarseVolume << " -> " << fineVolume;
    EXPECT_LT(fineDistance, 0.05);
}

TEST(MeshScan, OutputIsByteIdenticalForAnyThreadCount)
{
    TempDir dir;
    PhantomParams p = shape(PhantomShape::VERTEBRA, 80);
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    for (ElementMode mode : kModes) {
        std::string first[2];
        for (int threads : {1, 2, 8}) {
            std::atomic<std::uint64_t> seen{0};
            MeshParams params;
            params.iso = 150;
            params.mode = mode;
            VolumeMesh m;
            // The global limit defaults to the core count; raise it so 8 threads can run here.
            tbb::global_control limit(
                tbb::global_control::max_allowed_parallelism, std::size_t(threads));
            tbb::task_arena arena(threads);
            // The mesher as meshScan runs it, with the hook that sees its threads.
            auto mesh = [&] {
                return mode == ElementMode::VOXEL ? meshScan(scan, params)
                                                  : detail::meshCells(scan, params, &seen);
            };
            arena.execute([&] { m = mesh(); });
            MeshFileOptions options;
            options.heading = {"threads must not show"};
            const std::string stem = dir.file("t" + std::to_string(threads));
            writeMesh(stem + ".inp", m, options);
            writeMesh(stem + ".vtu", m, options);
            arena.execute(
                [&] { elevateToQuadratic(m); });  // --order 2 numbers its nodes in parallel too
            writeMesh(stem + "_q.vtu", m, options);
            const std::string bytes[2] = {
                readBytes(stem + ".inp"), readBytes(stem + ".vtu") + readBytes(stem + "_q.vtu")};
            if (threads == 1) {
                first[0] = bytes[0];
                first[1] = bytes[1];
            } else {
                EXPECT_TRUE(bytes[0] == first[0])
                    << elementModeName(mode) << " .inp differs at " << threads << " threads";
                EXPECT_TRUE(bytes[1] == first[1])
                    << elementModeName(mode) << " .vtu differs at " << threads << " threads";
            }
            if (threads == 8 && mode != ElementMode::VOXEL) {
                // On a loaded machine one worker can take every leaf of a run; a few more runs
                // give the others a chance (the bytes are checked above, once).
                for (int again = 0; again < 10 && std::bitset<64>(seen.load()).count() <= 1;
                     ++again) {
                    arena.execute([&] { mesh(); });
                }
                EXPECT_GT(std::bitset<64>(seen.load()).count(), 1u) << "only one thread took part";
            }
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
