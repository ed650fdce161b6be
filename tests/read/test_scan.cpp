// The sparse scan (scan.h): the image's minimum becomes the background and is not stored,
// every other value is stored exactly at its index, the index box is the image's, and the
// grid's transform is the geometry's, mirrored ones included.
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(Scan, MinimumIsTheBackgroundAndOtherValuesAreExact)
{
    DenseImage image;
    image.dims = {5, 4, 3};
    image.geometry.spacing = {0.5, 0.75, 2.0};
    image.geometry.origin = {-10, 20, -800};
    image.geometry.direction = {-1, 0, 0, 0, 1, 0, 0, 0, 1};  // mirrored x
    image.values.assign(image.voxelCount(), -1024.0f);
    image.values[image.index(1, 2, 0)] = 0.1f;
    image.values[image.index(4, 3, 2)] = 1900.5f;
    image.values[image.index(0, 0, 0)] = -1023.0f;
    const Scan scan = denseToScan(image);
    EXPECT_EQ(scan.grid->background(), -1024.0f);
    EXPECT_EQ(scan.grid->tree().activeVoxelCount(), 3u);  // only what differs from the minimum
    const auto acc = scan.grid->getConstAccessor();
    EXPECT_EQ(acc.getValue(openvdb::Coord(1, 2, 0)), 0.1f);
    EXPECT_EQ(acc.getValue(openvdb::Coord(4, 3, 2)), 1900.5f);
    EXPECT_EQ(acc.getValue(openvdb::Coord(0, 0, 0)), -1023.0f);
    EXPECT_EQ(acc.getValue(openvdb::Coord(2, 2, 2)), -1024.0f);
    EXPECT_EQ(acc.getValue(openvdb::Coord(-5, 0, 0)), -1024.0f);  // outside reads the background
    EXPECT_EQ(scan.indexBox, openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(4, 3, 2)));
    EXPECT_EQ(scan.geometry.origin, image.geometry.origin);
    // The grid's own transform maps an index where the geometry does.
    const openvdb::Vec3d w = scan.grid->transform().indexToWorld(openvdb::Vec3d(4, 3, 2));
    const auto want = image.geometry.indexToWorld(4, 3, 2);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(w[a], want[a], 1e-9);
}

}  // namespace
}  // namespace vdbmesh::test
