// The cube descriptor: every face listed counter-clockwise from outside, edges along their axis,
// the Kuhn split positive and covering the cube.
#include "vdbmesh/mesher/cube.h"

#include <gtest/gtest.h>

#include <set>

namespace vdbmesh {
namespace {

std::array<int, 3>
diff(int a, int b)
{
    const auto pa = cornerOffset(a), pb = cornerOffset(b);
    return {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
}

int
det(const std::array<int, 3>& u, const std::array<int, 3>& v, const std::array<int, 3>& w)
{
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
}

TEST(Cube, EdgesRunFromLowerCornerAlongTheirAxis)
{
    std::set<std::pair<int, int>> seen;
    for (int e = 0; e < kCubeEdges; ++e) {
        const auto d = diff(kEdgeCorners[e][0], kEdgeCorners[e][1]);
        std::array<int, 3> expected{0, 0, 0};
        expected[edgeAxis(e)] = 1;
        EXPECT_EQ(d, expected) << "edge " << e;
        EXPECT_EQ(edgeBetween(kEdgeCorners[e][1], kEdgeCorners[e][0]), e);
        seen.insert({kEdgeCorners[e][0], kEdgeCorners[e][1]});
    }
    EXPECT_EQ(seen.size(), 12u);
    EXPECT_EQ(edgeBetween(0, 7), -1);
    EXPECT_EQ(edgeBetween(0, 3), -1);
}

TEST(Cube, FacesAreCounterClockwiseSeenFromOutside)
{
    for (int f = 0; f < kCubeFaces; ++f) {
        const int axis = f / 2, side = f % 2;
        const auto& c = kFaceCorners[f];
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(cornerOffset(c[i])[axis], side) << "face " << f;
            EXPECT_NE(edgeBetween(c[i], c[(i + 1) % 4]), -1) << "face " << f << " not cyclic";
        }
        // Right-hand normal of (c0, c1, c2) against the outward axis direction.
        const auto u = diff(c[0], c[1]), v = diff(c[0], c[2]);
        const std::array<int, 3> n{
            u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        EXPECT_EQ(n[axis], side ? 1 : -1) << "face " << f;
    }
}

TEST(Cube, KuhnTetsArePositiveAndFillTheCube)
{
    int volume6 = 0;
    for (const auto& t : kKuhnTets) {
        const int d = det(diff(t[0], t[1]), diff(t[0], t[2]), diff(t[0], t[3]));
        EXPECT_EQ(d, 1);
        volume6 += d;
        EXPECT_EQ(t[0], 0);
        EXPECT_EQ(t[3], 7);
    }
    EXPECT_EQ(volume6, 6);
}

TEST(Cube, HexNodeOrderIsAbaqusC3D8)
{
    // C3D8: nodes 1-4 the bottom face counter-clockwise seen from the top, 5-8 above them.
    const std::array<std::array<int, 3>, 8> abaqus = {
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
    for (int n = 0; n < 8; ++n) EXPECT_EQ(cornerOffset(kHexNodeOrder[n]), abaqus[n]);
}

}  // namespace
}  // namespace vdbmesh
