// The classification rule (inside_rule.h): ties are inside, and the float value is compared
// as a double, so an isovalue between two floats splits them where it says.
#include "vdbmesh/mesher/inside_rule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vdbmesh::test {
namespace {

TEST(InsideRule, TiesAreInsideAndNoFloatRounding)
{
    EXPECT_TRUE(isInside(200.0f, 200.0));
    EXPECT_FALSE(isInside(199.0f, 200.0));
    EXPECT_TRUE(isInside(-500.0f, -1000.0));
    // 0.1f is a little above 0.1: an isovalue of 0.1 takes it, the next double above it not.
    EXPECT_TRUE(isInside(0.1f, 0.1));
    EXPECT_FALSE(isInside(0.1f, std::nextafter(double(0.1f), 1.0)));
}

}  // namespace
}  // namespace vdbmesh::test
