// The dense image (dense_image.h): x fastest, then y, then z, as ITK and NIfTI store voxels.
#include "vdbmesh/read/dense_image.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(DenseImage, XFastestThenYThenZ)
{
    DenseImage image;
    image.dims = {3, 4, 5};
    EXPECT_EQ(image.voxelCount(), 60u);
    EXPECT_EQ(image.index(0, 0, 0), 0u);
    EXPECT_EQ(image.index(1, 0, 0), 1u);
    EXPECT_EQ(image.index(0, 1, 0), 3u);
    EXPECT_EQ(image.index(0, 0, 1), 12u);
    EXPECT_EQ(image.index(2, 3, 4), 59u);
    image.dims = {100000, 100000, 3};  // no 32-bit overflow on a large scan
    EXPECT_EQ(image.index(0, 0, 2), std::size_t(2) * 100000 * 100000);
}

}  // namespace
}  // namespace vdbmesh::test
