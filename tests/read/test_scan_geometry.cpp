// Index space to world millimetres (scan_geometry.h): ITK's physical point formula on an
// oblique, mirrored, anisotropic geometry, its inverse, and the determinant's sign.
#include "vdbmesh/read/scan_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vdbmesh::test {
namespace {

TEST(ScanGeometry, WorldIsOriginPlusDirectionTimesSpacedIndex)
{
    ScanGeometry g;
    g.spacing = {0.5, 2.0, 1.25};
    g.origin = {-100, 50, 10};
    EXPECT_EQ(g.indexToWorld(2, 3, 4), (std::array<double, 3>{-99, 56, 15}));
    EXPECT_GT(g.determinant(), 0);
    // A rotation about z and a mirror of x: ITK's p = origin + D * (spacing .* index).
    const double a = 0.3, c = std::cos(a), s = std::sin(a);
    g.direction = {-c, -s, 0, -s, c, 0, 0, 0, 1};
    const auto p = g.indexToWorld(2, 3, 4);
    EXPECT_NEAR(p[0], -100 + (-c * 1.0 - s * 6.0), 1e-12);
    EXPECT_NEAR(p[1], 50 + (-s * 1.0 + c * 6.0), 1e-12);
    EXPECT_NEAR(p[2], 15, 1e-12);
    EXPECT_LT(g.determinant(), 0);  // mirrored: the mesher reverses its elements
    const auto q = g.worldToIndex(p);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[i], double(2 + i), 1e-12);
}

}  // namespace
}  // namespace vdbmesh::test
