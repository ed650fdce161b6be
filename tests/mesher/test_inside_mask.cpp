// The inside mask and the cell mask (inside_mask.h): inside by value whatever the active
// state, tiles voxelized but clipped to the scan's box, the cell mask the inside dilated by
// one in all 26 directions.
#include "vdbmesh/mesher/inside_mask.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

TEST(InsideMask, ByValueWithTilesClippedToTheScan)
{
    openvdb::FloatTree tree(0.0f);
    tree.setValue(Coord(3, 4, 5), 300.0f);
    tree.setValueOff(Coord(10, 4, 5), 900.0f);         // inactive bone is bone
    tree.setValue(Coord(11, 4, 5), 199.0f);            // below the isovalue
    tree.addTile(2, Coord(128, 0, 0), 1000.0f, true);  // a 128^3 tile reaching past the scan
    const CoordBBox scan(Coord(0), Coord(131, 63, 63));
    const auto inside = buildInsideMask(tree, 200.0, scan);
    EXPECT_TRUE(inside->isValueOn(Coord(3, 4, 5)));
    EXPECT_TRUE(inside->isValueOn(Coord(10, 4, 5)));
    EXPECT_FALSE(inside->isValueOn(Coord(11, 4, 5)));
    // The tile's part inside the scan: x 128..131, y and z 0..63.
    EXPECT_EQ(inside->activeVoxelCount(), 2u + 4u * 64u * 64u);
    EXPECT_TRUE(inside->isValueOn(Coord(131, 63, 63)));
    EXPECT_FALSE(inside->isValueOn(Coord(132, 0, 0)));

    openvdb::MaskTree one;
    one.setValueOn(Coord(0));
    const auto cells = buildCellMask(one);
    EXPECT_EQ(cells->activeVoxelCount(), 27u);
    CoordBBox box;
    cells->evalActiveVoxelBoundingBox(box);
    EXPECT_EQ(box, CoordBBox(Coord(-1), Coord(1)));
}

}  // namespace
}  // namespace vdbmesh::test
