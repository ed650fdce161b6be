// The synthetic scans (phantom.h): a sphere's HU inside, outside and on its surface, the
// default placement centred on the origin, noise that follows its seed, and shape names.
#include "vdbmesh/read/phantom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vdbmesh::test {
namespace {

TEST(Phantom, SphereValuesPlacementAndSeededNoise)
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {21, 21, 21};
    p.spacing = {{1.0, 1.0, 1.0}};
    p.radius = 6.0;
    const DenseImage s = makePhantom(p);
    ASSERT_EQ(s.voxelCount(), 21u * 21 * 21);
    EXPECT_EQ(s.values[s.index(10, 10, 10)], 1000.0f);  // the centre
    EXPECT_EQ(s.values[s.index(0, 0, 0)], 0.0f);        // a corner, far outside
    // On the surface (6 mm from the centre along x) the ramp is at its middle: 500 HU.
    EXPECT_NEAR(s.values[s.index(16, 10, 10)], 500.0f, 1.0f);
    const auto centre = s.geometry.indexToWorld(10, 10, 10);
    for (double c : centre) EXPECT_NEAR(c, 0.0, 1e-12);  // centred on the world origin
    EXPECT_NEAR(phantomSignedDistance(p, {6.0, 0, 0}), 0.0, 1e-12);
    EXPECT_LT(phantomSignedDistance(p, {0, 0, 0}), 0.0);

    PhantomParams v;
    v.dims = {24, 24, 16};
    v.noise = 40;
    v.seed = 3;
    const DenseImage a = makePhantom(v), b = makePhantom(v);
    EXPECT_EQ(a.values, b.values);  // the seed fixes the noise
    v.seed = 4;
    EXPECT_NE(makePhantom(v).values, a.values);
    EXPECT_EQ(parsePhantomShape("torus"), PhantomShape::TORUS);
    EXPECT_THROW(parsePhantomShape("cube"), std::invalid_argument);
    p.dims = {0, 4, 4};
    EXPECT_THROW(makePhantom(p), std::invalid_argument);
}

}  // namespace
}  // namespace vdbmesh::test
