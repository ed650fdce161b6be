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
    m.nodes.pop_back();  // node 5 is not used here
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

// Tet 0 with a second positive tet below z = 0 that shares nodes, not faces, with it.
CheckMesh
touchingTets(const CheckElement& second)
{
    CheckMesh m = twoTets(second);
    m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    return m;
}

TEST(MeshInvariants, TwoTetsMeetingAtAnEdgeAreNotManifoldThere)
{
    // Edge 0-1 is used in each direction by two boundary triangles; 0 and 1 have two link
    // edges leaving the same node.
    const InvariantReport r = checkMeshInvariants(touchingTets(tet(0, 1, 5, 6)), false);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.overusedFaces, 0u);
    EXPECT_EQ(r.nonPositiveElements, 0u);
    EXPECT_EQ(r.nonManifoldEdges, 2u);
    EXPECT_EQ(r.nonDiscVertices, 2u);
    EXPECT_EQ(r.boundaryShells, 1u);
}

TEST(MeshInvariants, TwoTetsMeetingAtAVertexGiveItALinkOfTwoDiscs)
{
    CheckMesh m = touchingTets(tet(0, 5, 4, 6));
    const InvariantReport r = checkMeshInvariants(m, false);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.nonPositiveElements, 0u);
    EXPECT_EQ(r.nonManifoldEdges, 0u);
    EXPECT_EQ(r.nonDiscVertices, 1u);
    EXPECT_EQ(r.boundaryTriangles, 8u);
}

}  // namespace
}  // namespace vdbmesh::test
