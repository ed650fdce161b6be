// The FE sets (fe_sets.h): the end node sets within the band of the lowest and highest extent
// along any axis, and the boundary faces of a lone tet.
#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/fe/fe_sets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vdbmesh::test {
namespace {

TEST(FeSets, EndSetsAlongTheAxisAndTheBoundaryOfALoneTet)
{
    VolumeMesh mesh;
    // A positive tet of edge nodes, and two nodes on no element, along z from 0 to 10.
    mesh.nodes = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 10, 0, 0, 0.4, 5, 5, 9.7};
    mesh.edgeNodes = 6;
    mesh.tets = {0, 1, 2, 3};
    FeSetsParams params;
    params.axis = {0, 0, 2};  // any length
    params.bandMm = 0.5;
    FeModel model;
    computeFeSets(mesh, params, model);
    EXPECT_EQ(model.axis, (std::array<double, 3>{0, 0, 1}));
    EXPECT_EQ(model.inferiorNodes, (std::vector<std::uint32_t>{0, 1, 2, 4}));
    EXPECT_EQ(model.superiorNodes, (std::vector<std::uint32_t>{3, 5}));
    EXPECT_EQ(model.boundaryFaces.size(), 4u);  // every face of the lone tet
    // Along -x the ends swap places; the band is measured along the axis.
    params.axis = {-1, 0, 0};
    computeFeSets(mesh, params, model);
    EXPECT_EQ(model.inferiorNodes, (std::vector<std::uint32_t>{5}));
}

}  // namespace
}  // namespace vdbmesh::test
