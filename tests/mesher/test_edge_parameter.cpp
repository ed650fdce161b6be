#include "vdbmesh/mesher/edge_parameter.h"

#include <gtest/gtest.h>

namespace vdbmesh {
namespace {

TEST(EdgeParameter, SdfBlendsMidpointAndLinearPoint)
{
    // inside 900, outside 100, iso 500: linear point halfway; iso 700: a quarter from inside.
    EXPECT_DOUBLE_EQ(edgeParameter(900, 100, 700, 1.0), 0.25);
    EXPECT_DOUBLE_EQ(edgeParameter(900, 100, 700, 0.0), 0.5);
    EXPECT_DOUBLE_EQ(edgeParameter(900, 100, 700, 0.2), 0.5 + 0.2 * (0.25 - 0.5));
}

TEST(EdgeParameter, ValueEqualToIsoIsClampedAwayFromTheCorner)
{
    // A tie puts the linear point on the inside corner; the clamp keeps elements non-flat.
    EXPECT_DOUBLE_EQ(edgeParameter(500, 100, 500, 1.0), kEdgeTau);
    EXPECT_GE(edgeParameter(500, 499.999999, 500, 1.0), kEdgeTau);
    EXPECT_LE(edgeParameter(1e9, 499.999999, 500, 1.0), 1.0 - kEdgeTau);
}

}  // namespace
}  // namespace vdbmesh
