// The bucket grid of boundary triangles (surface_index.h): a triangle dragged across the
// surface meets it, the same triangle in place meets nothing but what it shares, and triangles
// registered after the grid was built are found as the mesh's own are. The leashed index
// answers as the bucket grid does for every move within its drift.
#include "improve/surface_index.h"

#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace vdbmesh::test {
namespace {

std::vector<detail::SurfaceTriangle>
boundaryTriangles(const VolumeMesh& mesh)
{
    std::vector<detail::SurfaceTriangle> triangles;
    for (const ElementFace& f : boundaryFaces(mesh)) {
        std::array<std::uint32_t, 4> c;
        if (faceCorners(mesh, f.element, f.face, c) == 3) triangles.push_back({c[0], c[1], c[2]});
    }
    return triangles;
}

Vec3
positionOf(const VolumeMesh& mesh, std::uint32_t v)
{
    return {mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
}

TEST(SurfaceIndex, FindsTheTrianglesAMovedNodeDragsAcrossTheSurface)
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {20, 20, 20};
    const DenseImage image = makePhantom(p);
    MeshParams params;
    params.iso = 500;
    VolumeMesh mesh = meshScan(denseToScan(image), params);
    const auto triangles = boundaryTriangles(mesh);
    ASSERT_GT(triangles.size(), 100u);
    // A triangle, and the one whose centroid is farthest from it (the far side of the sphere).
    const detail::SurfaceTriangle near = triangles.front();
    const auto centroid = [&](const detail::SurfaceTriangle& t) {
        Vec3 c{0, 0, 0};
        for (std::uint32_t v : t) {
            for (int a = 0; a < 3; ++a) c[a] += positionOf(mesh, v)[a] / 3;
        }
        return c;
    };
    const auto distance2 = [](const Vec3& a, const Vec3& b) {
        return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
            (a[2] - b[2]) * (a[2] - b[2]);
    };
    const Vec3 target = centroid(near);
    const detail::SurfaceTriangle far =
        *std::max_element(triangles.begin(), triangles.end(), [&](const auto& a, const auto& b) {
            return distance2(centroid(a), target) < distance2(centroid(b), target);
        });
    const auto holdsAny = [&](const detail::SurfaceTriangle& of) {
        return [of](const detail::SurfaceTriangle& t) {
            for (std::uint32_t v : t) {
                if (std::find(of.begin(), of.end(), v) != of.end()) return true;
            }
            return false;
        };
    };
    detail::SurfaceIndex index(mesh, image.geometry);
    detail::SurfaceIndex::Marks marks;
    EXPECT_FALSE(index.crosses({far}, holdsAny(far), marks)) << "in place it meets nothing";
    // One corner dragged onto the near triangle's centroid: the far triangle now reaches
    // through the sphere to the near one (touching counts as meeting).
    const detail::SurfaceIndex::MovedNode dragged{far[0], target};
    EXPECT_TRUE(index.crosses({far}, holdsAny(far), marks, &dragged));

    // The same with the near triangle registered after the grid was built: a grid of the
    // sphere without it does not find it, one that has it added does.
    VolumeMesh shifted = mesh;
    for (std::uint32_t v : near) {
        for (int a = 0; a < 3; ++a) shifted.nodes[3 * v + a] += 100.0;  // far outside the sphere
    }
    detail::SurfaceIndex later(shifted, image.geometry);
    const auto skipNear = [&](const detail::SurfaceTriangle& t) {
        return holdsAny(far)(t) || holdsAny(near)(t);
    };
    const detail::SurfaceIndex::MovedNode alsoDragged{far[0], target};
    EXPECT_FALSE(later.crosses({far}, skipNear, marks, &alsoDragged))
        << "the rest of the surface is missed by this drag";
    for (std::uint32_t v : near) {
        for (int a = 0; a < 3; ++a) shifted.nodes[3 * v + a] -= 100.0;  // back where it was
    }
    later.add(near);
    EXPECT_TRUE(later.crosses({far}, holdsAny(far), marks, &alsoDragged));
}

// A trabecular core, whose plates put other sheets of the surface within a voxel of most
// boundary nodes: surface nodes moved at random within the drift, each move checked by both
// indices first (the bucket grid told of the new triangles, as the relaxation did), and every
// answer the same. Moves that cross and moves that do not both occur.
TEST(LeashedSurfaceIndex, AnswersAsTheBucketGridForMovesWithinItsDrift)
{
    PhantomParams p;
    p.shape = PhantomShape::TRABECULAR;
    p.dims = {32, 32, 32};
    p.spacing = {{0.025, 0.025, 0.025}};
    p.cellSize = 0.4;
    p.boneFraction = 0.25;
    p.noise = 40;
    const DenseImage image = makePhantom(p);
    MeshParams params;
    params.iso = trabecularMiddleGrey(p.voxelType);
    VolumeMesh mesh = meshScan(denseToScan(image), params);
    const auto triangles = boundaryTriangles(mesh);
    ASSERT_GT(triangles.size(), 1000u);
    std::vector<std::vector<detail::SurfaceTriangle>> fans(mesh.nodeCount());
    for (const auto& t : triangles) {
        for (std::uint32_t v : t) fans[v].push_back(t);
    }
    constexpr double kDrift = 0.25;
    detail::SurfaceIndex grid(mesh, image.geometry);
    detail::SurfaceIndex::Marks marks;
    const detail::LeashedSurfaceIndex leashed(mesh, image.geometry, kDrift);
    std::vector<Vec3> anchors(mesh.nodeCount());
    for (std::uint32_t v = 0; v < mesh.nodeCount(); ++v)
        anchors[v] = image.geometry.worldToIndex(positionOf(mesh, v));
    std::mt19937_64 random(7);
    std::uniform_int_distribution<std::uint64_t> node(
        mesh.cornerNodes, mesh.cornerNodes + mesh.edgeNodes - 1);
    std::uniform_real_distribution<double> offset(-kDrift, kDrift);
    int crossing = 0, clear = 0;
    for (int move = 0; move < 4000; ++move) {
        const auto v = std::uint32_t(node(random));
        const Vec3& a = anchors[v];
        const Vec3 to = image.geometry.indexToWorld(
            a[0] + offset(random), a[1] + offset(random), a[2] + offset(random));
        const auto holdsV = [v](const detail::SurfaceTriangle& t) {
            return t[0] == v || t[1] == v || t[2] == v;
        };
        const detail::SurfaceIndex::MovedNode moved{v, to};
        const bool crosses = grid.crosses(fans[v], holdsV, marks, &moved);
        ASSERT_EQ(leashed.crosses(fans[v], holdsV, &moved), crosses) << "move " << move;
        ++(crosses ? crossing : clear);
        if (!crosses) {
            std::copy(to.begin(), to.end(), &mesh.nodes[3 * std::size_t(v)]);
            for (const auto& t : fans[v]) grid.add(t);
        }
    }
    EXPECT_GT(crossing, 100);
    EXPECT_GT(clear, 100);
}

}  // namespace
}  // namespace vdbmesh::test
