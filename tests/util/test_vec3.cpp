// The one 3-vector and its operations (vec3.h): the values of each on vectors whose results
// are exact in binary, and sixTetVolume's sign and size on the unit tet.
#include "vdbmesh/util/vec3.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

using detail::cross;
using detail::dot;
using detail::norm;
using detail::sixTetVolume;
using detail::sub;

TEST(Vec3, OperationsOnExactValues)
{
    const Vec3 a{1.5, -2, 4}, b{0.5, 1, -3};
    EXPECT_EQ(sub(a, b), (Vec3{1, -3, 7}));
    EXPECT_EQ(dot(a, b), 0.75 - 2 - 12);
    EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
    EXPECT_EQ(cross(a, b), (Vec3{2, -(-4.5 - 2), 1.5 + 1}));
    EXPECT_EQ(dot(cross(a, b), a), 0.0);  // orthogonal to both
    EXPECT_EQ(norm(Vec3{3, 4, 12}), 13.0);
}

TEST(Vec3, SixTetVolumeIsSignedAndScales)
{
    const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    EXPECT_EQ(sixTetVolume(o, x, y, z), 1.0);              // positive: the mesher's orientation
    EXPECT_EQ(sixTetVolume(o, y, x, z), -1.0);             // one swap inverts it
    EXPECT_EQ(sixTetVolume(o, x, y, Vec3{1, 1, 0}), 0.0);  // flat
    const Vec3 s{10, 20, 30};  // translation does not change it; scaling by 2 gives 8x
    EXPECT_EQ(sixTetVolume(s, Vec3{12, 20, 30}, Vec3{10, 22, 30}, Vec3{10, 20, 32}), 8.0);
}

}  // namespace
}  // namespace vdbmesh::test
