// The table proofs' geometry (exact_cell_geometry.h): corners where cube.h puts them, edge
// nodes at their parameter from the inside corner, exact positions at the parameter box's
// corners, and the orientation predicate's sign.
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/tables/exact_cell_geometry.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

using namespace detail;

TEST(ExactCellGeometry, VerticesWhereTheCubeAndTheParametersPutThem)
{
    double t[kCubeEdges];
    for (int e = 0; e < kCubeEdges; ++e) t[e] = 0.25;
    const unsigned caseIndex = 1;  // corner 0 inside: its three edges run from it
    for (int c = 0; c < 8; ++c) {
        const auto o = cornerOffset(c);
        EXPECT_EQ(
            vertexPosition(caseIndex, c, t), (Vec3{double(o[0]), double(o[1]), double(o[2])}));
        EXPECT_EQ(exactVertexPosition(caseIndex, c, 0),
            (ExactPoint{o[0] * kExactScale, o[1] * kExactScale, o[2] * kExactScale}));
    }
    // Edge 0 (corner 0 to corner 1, along x) at 0.25 from corner 0, the inside one.
    EXPECT_EQ(vertexPosition(caseIndex, kEdgeVertexBase + 0, t), (Vec3{0.25, 0, 0}));
    // Exact: tau (bit clear) or 1 - tau (bit set) from the inside corner.
    EXPECT_EQ(exactVertexPosition(caseIndex, kEdgeVertexBase + 0, 0), (ExactPoint{1, 0, 0}));
    EXPECT_EQ(exactVertexPosition(caseIndex, kEdgeVertexBase + 0, 1u),
        (ExactPoint{kExactScale - 1, 0, 0}));
    // From the other end when corner 1 is the inside one.
    EXPECT_EQ(exactVertexPosition(2, kEdgeVertexBase + 0, 0), (ExactPoint{kExactScale - 1, 0, 0}));
    EXPECT_EQ(vertexPosition(0, kCentreVertex, t), (Vec3{0.5, 0.5, 0.5}));
    const ExactPoint o{0, 0, 0}, x{kExactScale, 0, 0}, y{0, kExactScale, 0}, z{0, 0, kExactScale};
    EXPECT_GT(orient3dExact(o, x, y, z), 0);
    EXPECT_LT(orient3dExact(o, y, x, z), 0);
    EXPECT_EQ(orient3d(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}), 1.0);
    EXPECT_EQ(vertexFaceMask(kCentreVertex), 0u);
}

}  // namespace
}  // namespace vdbmesh::test
