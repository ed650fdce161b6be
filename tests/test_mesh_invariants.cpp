// The invariant checker itself: every mesh test leans on it, so it must pass a conforming mesh
// and catch the faults it claims to catch.
#include "support/mesh_invariants.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

CheckElement
tet(int a, int b, int c, int d)
{
    CheckElement e;
    e.nodes = {a, b, c, d};
    return e;
}

// Tet 0 = (0, 1, 2, 3) above the triangle (0, 1, 2) in the plane z = 0; nodes 4 and 5 are
// below and above it.
CheckMesh
twoTets(const CheckElement& second)
{
    CheckMesh m;
    m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.2, 0.2, 0.5}};
    m.elements = {tet(0, 1, 2, 3), second};
    return m;
}

TEST(MeshInvariants, TwoTetsAcrossAFaceAreOneClosedSolid)
{
    CheckMesh m = twoTets(tet(0, 2, 1, 4));
    m.nodes.pop_back();   // node 5 is not used here
    const InvariantReport r = checkMeshInvariants(m, false);
    EXPECT_TRUE(r.ok()) << r.firstProblem;
    EXPECT_EQ(r.overusedFaces, 0u);
    EXPECT_EQ(r.boundaryTriangles, 6u);
    EXPECT_EQ(r.boundaryShells, 1u);
    EXPECT_NEAR(r.volume, 2.0 / 6.0, 1e-12);
}

TEST(MeshInvariants, TwoTetsOnTheSameSideOfAFaceOveruseIt)
{
    // Both positive, both above (0, 1, 2): the face is seen from the same side twice.
    const InvariantReport r = checkMeshInvariants(twoTets(tet(0, 1, 2, 5)), false);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.overusedFaces, 1u);
    EXPECT_EQ(r.nonPositiveElements, 0u);
}

TEST(MeshInvariants, AFaceOfThreeTetsIsOverused)
{
    CheckMesh m = twoTets(tet(0, 2, 1, 4));
    m.elements.push_back(tet(0, 1, 2, 5));
    const InvariantReport r = checkMeshInvariants(m, false);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.overusedFaces, 1u);
}

}  // namespace
}  // namespace vdbmesh::test
