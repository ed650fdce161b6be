// The mesh between stages (volume_mesh.h): counts from the flat arrays, where the mid-edge
// nodes start, and the LPS-to-RAS turn that keeps every element positive.
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/util/vec3.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(VolumeMesh, CountsAndTheRasTurnKeepsOrientation)
{
    VolumeMesh mesh;
    mesh.nodes = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 3, 4};
    mesh.cornerNodes = 3;
    mesh.edgeNodes = 1;
    mesh.centreNodes = 1;
    mesh.tets = {0, 1, 2, 3};
    EXPECT_EQ(mesh.nodeCount(), 5u);
    EXPECT_EQ(mesh.tetCount(), 1u);
    EXPECT_EQ(mesh.elementCount(), 1u);
    EXPECT_EQ(mesh.firstMidEdgeNode(), 5u);
    EXPECT_FALSE(mesh.quadratic());
    auto volume = [&] {
        auto p = [&](int v) {
            return Vec3{mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
        };
        return detail::sixTetVolume(p(0), p(1), p(2), p(3));
    };
    EXPECT_EQ(volume(), 1.0);
    convertToRas(mesh);
    EXPECT_EQ(std::vector<double>(mesh.nodes.begin() + 12, mesh.nodes.end()),
        (std::vector<double>{-2, -3, 4}));
    EXPECT_EQ(volume(), 1.0);  // a rotation about z, not a mirror
}

}  // namespace
}  // namespace vdbmesh::test
