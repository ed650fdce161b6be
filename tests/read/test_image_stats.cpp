// What `vdbmesh info` computes (image_stats.h): the axis codes of a geometry, the range, mean and
// histogram, and a bone isovalue between soft tissue and bone.
#include "vdbmesh/read/image_stats.h"

#include <gtest/gtest.h>

#include <numeric>

namespace vdbmesh::test {
namespace {

TEST(ImageStats, AxisCodesRangeHistogramAndBoneIso)
{
    ScanGeometry g;  // identity in LPS: i to the left, j to posterior, k to superior
    EXPECT_EQ(axisCodes(g), "L-P-S");
    g.direction = {-1, 0, 0, 0, 0, 1, 0, -1, 0};  // columns: -x, -z, +y
    EXPECT_EQ(axisCodes(g), "R-I-P");

    DenseImage image;
    image.dims = {10, 10, 10};
    image.values.assign(image.voxelCount(), -1000.0f);                 // air
    for (std::size_t v = 0; v < 600; ++v) image.values[v] = 40.0f;     // soft tissue
    for (std::size_t v = 600; v < 700; ++v) image.values[v] = 900.0f;  // bone
    const ImageStats s = computeImageStats(image, 10);
    EXPECT_EQ(s.minimum, -1000.0f);
    EXPECT_EQ(s.maximum, 900.0f);
    EXPECT_DOUBLE_EQ(s.mean, (300 * -1000.0 + 600 * 40.0 + 100 * 900.0) / 1000.0);
    ASSERT_EQ(s.histogram.size(), 10u);
    EXPECT_EQ(std::accumulate(s.histogram.begin(), s.histogram.end(), std::size_t(0)), 1000u);
    EXPECT_EQ(s.histogram.front(), 300u);
    EXPECT_EQ(s.histogram.back(), 100u);
    EXPECT_GT(s.suggestedBoneIso, 40.0);
    EXPECT_LT(s.suggestedBoneIso, 900.0);
}

}  // namespace
}  // namespace vdbmesh::test
