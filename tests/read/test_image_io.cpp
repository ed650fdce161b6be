// Medical image files through ITK (image_io.h): every writable format reads back the same
// values and geometry, the header alone agrees with the image, and non-finite values are
// refused naming the file.
#include "support/temp_dir.h"

#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vdbmesh::test {
namespace {

TEST(ImageIo, FormatsRoundTripValuesAndGeometry)
{
    DenseImage image;
    image.dims = {5, 4, 3};
    image.geometry.spacing = {0.5, 0.75, 1.25};
    image.geometry.origin = {-120.5, 33.25, -800};
    const double a = 0.3;
    image.geometry.direction = {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
    image.values.resize(image.voxelCount());
    for (std::size_t v = 0; v < image.values.size(); ++v) image.values[v] = float(v) * 1.5f - 20;
    TempDir dir;
    for (const char* name : {"s.nii.gz", "s.nii", "s.nrrd", "s.mha"}) {
        writeImage(dir.file(name), image);
        const DenseImage back = readImage(dir.file(name));
        EXPECT_EQ(back.dims, image.dims) << name;
        EXPECT_EQ(back.values, image.values) << name;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(back.geometry.spacing[i], image.geometry.spacing[i], 1e-6) << name;
            EXPECT_NEAR(back.geometry.origin[i], image.geometry.origin[i], 1e-4) << name;
        }
        for (int i = 0; i < 9; ++i)
            EXPECT_NEAR(back.geometry.direction[i], image.geometry.direction[i], 1e-6) << name;
        const ImageHeader header = readImageHeader(dir.file(name));
        EXPECT_EQ(header.dims, image.dims) << name;
        EXPECT_EQ(header.geometry.origin, back.geometry.origin) << name;
    }
    image.values[7] = std::numeric_limits<float>::quiet_NaN();
    try {
        checkFiniteValues("nan.nii", image);
        FAIL() << "a NaN was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("nan.nii", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace vdbmesh::test
