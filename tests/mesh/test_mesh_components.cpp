// Components of a mesh (mesh_components.h): elements joined through a shared node, not only a
// shared face; sizes largest first.
#include "vdbmesh/mesh/mesh_components.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(MeshComponents, SharedNodesJoinAndSizesComeLargestFirst)
{
    VolumeMesh mesh;
    mesh.nodes.assign(3 * 12, 0.0);  // positions do not matter here
    // Tets 0 and 1 share only node 3; tet 2 is apart; the hex shares node 11 with tet 2.
    mesh.tets = {0, 1, 2, 3, 3, 4, 5, 6, 7, 8, 9, 10};
    mesh.hexes = {11, 11, 11, 11, 11, 11, 11, 11};  // degenerate, but only ids count
    EXPECT_EQ(componentSizes(mesh), (std::vector<std::uint64_t>{2, 1, 1}));
    mesh.tets[11] = 11;  // tet 2 now touches the hex
    EXPECT_EQ(componentSizes(mesh), (std::vector<std::uint64_t>{2, 2}));
    EXPECT_TRUE(componentSizes(VolumeMesh{}).empty());
}

}  // namespace
}  // namespace vdbmesh::test
