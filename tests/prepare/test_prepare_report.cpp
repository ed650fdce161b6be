// What the clean-up reports (prepare_report.h): the components largest first with their
// volume in mm^3 and the world point of their first voxel, and what was removed and filled.
#include "support/test_images.h"

#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/prepare/prepare_report.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(PrepareReport, PartsLargestFirstInMillimetres)
{
    DenseImage image = zeroImage(20, 12, 12);  // voxels of 0.5 x 0.75 x 1 mm
    auto fill = [&](int x0, int x1, float v) {
        for (int k = 2; k < 6; ++k)
            for (int j = 2; j < 6; ++j)
                for (int i = x0; i < x1; ++i) image.values[image.index(i, j, k)] = v;
    };
    fill(2, 4, 1000);                            // 2 x 4 x 4 = 32 voxels
    fill(8, 14, 1000);                           // 96 voxels, the largest
    image.values[image.index(10, 3, 3)] = 0;     // a cavity inside it
    image.values[image.index(17, 9, 9)] = 1000;  // a one-voxel island
    PrepareParams params;
    params.iso = 500;
    params.minVolumeMm3 = 0;
    params.keepLargest = false;
    params.fillCavities = true;
    const PrepareReport r = prepareField(image, params);
    ASSERT_EQ(r.components.size(), 3u);
    EXPECT_EQ(r.components[0].voxels, 95u);
    EXPECT_EQ(r.components[1].voxels, 32u);
    EXPECT_EQ(r.components[2].voxels, 1u);
    EXPECT_DOUBLE_EQ(r.components[1].volumeMm3, 32 * 0.5 * 0.75 * 1.0);
    const auto first = image.geometry.indexToWorld(2, 2, 2);  // the 32-voxel block's first voxel
    EXPECT_EQ(r.components[1].worldPoint, first);
    ASSERT_EQ(r.cavities.size(), 1u);
    EXPECT_EQ(r.cavities[0].voxels, 1u);
    EXPECT_EQ(r.filledCavities, 1u);
    EXPECT_EQ(r.filledVoxels, 1u);
    EXPECT_EQ(r.removedComponents, 0u);
}

}  // namespace
}  // namespace vdbmesh::test
