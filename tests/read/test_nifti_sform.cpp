// The geometry read from a NIfTI sform that ITK refuses: nibabel's spacing and origin, the
// nearest rotation as the direction, and a refusal beyond the tolerance that says how far off.
#include "read/nifti_sform.h"

#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vdbmesh::test {
namespace {

// A VerSe label map's sform (P-I-R turned 4.6 degrees, spacing 1 x 1 x 2.000296).
detail::NiftiLayout
verseLayout()
{
    detail::NiftiLayout layout;
    layout.sformCode = 2;
    layout.pixdim = {1.0f, 1.0f, 2.000296f};
    layout.srow = {3.57263722e-02f, -2.85262847e-03f, 1.99901104e+00f, -77.6940231f,
        -9.96186852e-01f, 7.95440376e-02f, 7.16907680e-02f, 218.001541f, -7.95951635e-02f,
        -9.96827245e-01f, 1.37264692e-07f, -808.578003f};
    return layout;
}

TEST(NiftiSform, RotatedSformGivesNibabelsPointsInLps)
{
    const auto layout = verseLayout();
    const auto read = detail::sformGeometry("verse.nii", layout);
    EXPECT_LT(read.deviation, 1e-6);
    EXPECT_NE(read.note.find("orientation from the sform"), std::string::npos) << read.note;
    EXPECT_EQ(read.note.find("disagrees"), std::string::npos) << read.note;
    // Every corner of a 30 x 26 x 18 grid where nibabel puts it (srow times the index, RAS),
    // with x and y negated (LPS), to far below a voxel.
    for (int i : {0, 29}) {
        for (int j : {0, 25}) {
            for (int k : {0, 17}) {
                const auto p = read.geometry.indexToWorld(i, j, k);
                for (int r = 0; r < 3; ++r) {
                    const double ras = double(layout.srow[4 * r]) * i +
                        double(layout.srow[4 * r + 1]) * j + double(layout.srow[4 * r + 2]) * k +
                        layout.srow[4 * r + 3];
                    EXPECT_NEAR(p[r], r < 2 ? -ras : ras, 1e-5) << i << "," << j << "," << k;
                }
            }
        }
    }
    // The direction is a rotation to double precision, whatever the float sform held.
    const auto& d = read.geometry.direction;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            double dot = 0;
            for (int r = 0; r < 3; ++r) dot += d[3 * r + a] * d[3 * r + b];
            EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-14);
        }
    }
    EXPECT_NEAR(read.geometry.spacing[2], 2.000296, 1e-6);
}

TEST(NiftiSform, MirroredSformStaysMirrored)
{
    auto layout = verseLayout();
    for (int r = 0; r < 3; ++r) layout.srow[4 * r] = -layout.srow[4 * r];
    const auto read = detail::sformGeometry("mirrored.nii", layout);
    EXPECT_LT(read.geometry.determinant(), 0);
    const auto p = read.geometry.indexToWorld(10, 0, 0);
    EXPECT_NEAR(p[0], -(-10 * double(3.57263722e-02f) - 77.6940231), 1e-4);
}

TEST(NiftiSform, ShearBeyondTheToleranceIsRefusedWithItsSize)
{
    auto layout = verseLayout();
    for (int r = 0; r < 3; ++r) layout.srow[4 * r + 1] += 1e-2f * layout.srow[4 * r];
    try {
        detail::sformGeometry("sheared.nii", layout);
        FAIL() << "a shear of 1e-2 was read";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("sheared.nii: the sform's axes are not orthonormal"), std::string::npos)
            << what;
        EXPECT_NE(what.find("is 0.0099"), std::string::npos) << what;  // cos of the axes' angle
    }
    // Just inside the tolerance it is read, orthonormalised.
    layout = verseLayout();
    for (int r = 0; r < 3; ++r) layout.srow[4 * r + 1] += 5e-5f * layout.srow[4 * r];
    EXPECT_NO_THROW(detail::sformGeometry("slightly_sheared.nii", layout));
}

TEST(NiftiSform, PixdimThatDisagreesIsNamedAndTheSformWins)
{
    auto layout = verseLayout();
    layout.pixdim[2] = 2.5f;
    const auto read = detail::sformGeometry("pixdim.nii", layout);
    EXPECT_NE(read.note.find("pixdim 1 x 1 x 2.5 mm disagrees"), std::string::npos) << read.note;
    EXPECT_NEAR(read.geometry.spacing[2], 2.000296, 1e-6);
}

TEST(NiftiSform, NoSformIsRefused)
{
    auto layout = verseLayout();
    layout.sformCode = 0;
    EXPECT_THROW(detail::sformGeometry("nosform.nii", layout), InputError);
}

TEST(NiftiSform, OnlyTheOrientationRefusalIsTakenOver)
{
    EXPECT_TRUE(detail::isOrientationRefusal(
        "ITK only supports orthonormal direction cosines.  No orthonormal definition found!"));
    EXPECT_FALSE(detail::isOrientationRefusal("Could not read the header"));
}

}  // namespace
}  // namespace vdbmesh::test
