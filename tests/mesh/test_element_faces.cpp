// ABAQUS face numbering (element_faces.h): ABAQUS orders every face of a solid element so that
// its right-hand normal points into the element; for a positive tet and a positive hex every
// face here does, and faceCorners finds them by the written element order, hexes first.
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/util/vec3.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

using detail::cross;
using detail::dot;
using detail::sub;

Vec3
nodeAt(const VolumeMesh& m, std::uint32_t v)
{
    return {m.nodes[3 * v], m.nodes[3 * v + 1], m.nodes[3 * v + 2]};
}

TEST(ElementFaces, EveryFaceNormalPointsIntoTheElement)
{
    VolumeMesh mesh;
    // A unit hex in C3D8 order (bottom counter-clockwise seen from below is 0-1-2-3 seen from
    // above; top 4-7), then a positive tet on nodes 8-11.
    mesh.nodes = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 5, 0, 0,
        6, 0, 0, 5, 1, 0, 5, 0, 1};
    mesh.hexes = {0, 1, 2, 3, 4, 5, 6, 7};
    mesh.tets = {8, 9, 10, 11};
    const Vec3 centres[2] = {{0.5, 0.5, 0.5}, {5.25, 0.25, 0.25}};
    for (std::uint64_t element = 0; element < 2; ++element) {
        for (int face = 1; face <= (element == 0 ? 6 : 4); ++face) {
            std::array<std::uint32_t, 4> c{};
            const int n = faceCorners(mesh, element, face, c);
            ASSERT_EQ(n, element == 0 ? 4 : 3);
            const Vec3 a = nodeAt(mesh, c[0]), b = nodeAt(mesh, c[1]), d = nodeAt(mesh, c[2]);
            const Vec3 normal = cross(sub(b, a), sub(d, a));
            EXPECT_LT(dot(normal, sub(a, centres[element])), 0)
                << "element " << element << " face S" << face << " points outward";
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
