// The OpenVDB classes compiled once (vdb_trees.h): the tree operations the mesher builds on,
// on each of the three trees: values set and read, a topology union that voxelizes tiles, and
// leaf order by origin.
#include "vdbmesh/util/vdb_trees.h"

#include <openvdb/tree/LeafManager.h>

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

using openvdb::Coord;

TEST(VdbTrees, TheOperationsTheMesherUses)
{
    openvdb::FloatTree values(-1000.0f);
    values.setValue(Coord(9, -3, 4), 250.5f);
    EXPECT_EQ(values.getValue(Coord(9, -3, 4)), 250.5f);
    EXPECT_EQ(values.getValue(Coord(0)), -1000.0f);

    openvdb::MaskTree mask;
    mask.setValueOn(Coord(9, -3, 4));
    mask.addTile(1, Coord(16, 0, 0), true, true);  // one 8^3 tile
    openvdb::UInt32Tree ids(7u);
    ids.topologyUnion(mask);
    ids.voxelizeActiveTiles();
    EXPECT_EQ(ids.activeVoxelCount(), 1u + 512u);
    EXPECT_EQ(ids.leafCount(), 2u);
    openvdb::tree::LeafManager<openvdb::UInt32Tree> leaves(ids);
    ASSERT_EQ(leaves.leafCount(), 2u);
    EXPECT_EQ(leaves.leaf(0).origin(), Coord(8, -8, 0));  // origins in (x, y, z) order
    EXPECT_EQ(leaves.leaf(1).origin(), Coord(16, 0, 0));
    leaves.leaf(1).setValueOnly(0, 42u);
    EXPECT_EQ(ids.getValue(Coord(16, 0, 0)), 42u);
    EXPECT_EQ(ids.getValue(Coord(17, 0, 0)), 7u);  // the background, as the union left it
}

}  // namespace
}  // namespace vdbmesh::test
