// latticeEdgeOf (lattice_edge.h): the edge of a node on every axis, in a mirrored, rotated,
// anisotropic geometry, and keys that are unique per edge and ordered for negative indices.
#include "vdbmesh/mesher/lattice_edge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace vdbmesh::test {
namespace {

TEST(LatticeEdge, FindsTheEdgeOfANodeInAnObliqueGeometry)
{
    ScanGeometry g;
    g.spacing = {0.664, 0.664, 1.25};
    g.origin = {-120.5, 60.25, -800.0};
    const double a = 0.3;
    g.direction = {-std::cos(a), -std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1};
    std::set<std::uint64_t> keys;
    for (int axis = 0; axis < 3; ++axis) {
        for (int i = -3; i <= 3; i += 3) {
            double idx[3] = {double(i), double(2 - i), double(i + 5)};
            idx[axis] += 0.3;  // 0.3 along the edge from its lower end
            const LatticeEdge e = latticeEdgeOf(g, g.indexToWorld(idx[0], idx[1], idx[2]));
            EXPECT_EQ(e.axis, axis);
            EXPECT_EQ(e.lower, (std::array<std::int64_t, 3>{i, 2 - i, i + 5}));
            EXPECT_NEAR(e.fraction, 0.3, 1e-9);
            keys.insert(e.key());
        }
    }
    EXPECT_EQ(keys.size(), 9u);  // one key per edge
    // Keys of lattice points order as x within y within z, negative indices too.
    EXPECT_LT(latticePointKey(-1, 0, 0), latticePointKey(0, 0, 0));
    EXPECT_LT(latticePointKey(5, -1, 0), latticePointKey(-5, 0, 0));
    EXPECT_LT(latticePointKey(5, 5, -1), latticePointKey(-5, -5, 0));
    // ... and unpack to their points.
    for (const std::array<std::int64_t, 3> p :
        {std::array<std::int64_t, 3>{-1, 0, 7}, {(1 << 20) - 1, -(1 << 20), 3}, {12, -345, 6789}})
        EXPECT_EQ(latticePointOfKey(latticePointKey(p[0], p[1], p[2])), p);
}

}  // namespace
}  // namespace vdbmesh::test
