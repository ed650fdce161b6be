// Shape measures against values computed by hand, and the error/warning criteria on an
// inverted element and a sliver.
#include "vdbmesh/quality/element_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace vdbmesh::test {
namespace {

const double kRightTetDihedral = std::acos(1 / std::sqrt(3.0)) * 180 / M_PI;  // 54.7356 degrees

TEST(ElementQuality, RegularTetScoresOne)
{
    // Alternate corners of a cube: a regular tet of edge sqrt 2, positively oriented.
    const ElementQuality q = tetQuality({{{0, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 1, 1}}});
    EXPECT_NEAR(q.volume, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(q.scaledJacobian, 1.0, 1e-12);
    EXPECT_NEAR(q.radiusRatio, 1.0, 1e-12);
    EXPECT_NEAR(q.shapeFactor, 1.0, 1e-12);
    EXPECT_NEAR(q.edgeRatio, 1.0, 1e-12);
    EXPECT_NEAR(q.minFaceAngle, 60.0, 1e-9);
    EXPECT_NEAR(q.maxFaceAngle, 60.0, 1e-9);
    EXPECT_NEAR(q.minDihedral, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-9);  // 70.53 degrees
    EXPECT_NEAR(q.maxDihedral, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-9);
}

TEST(ElementQuality, RightTetByHand)
{
    const ElementQuality q = tetQuality({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(q.minDihedral, kRightTetDihedral, 1e-9);
    EXPECT_NEAR(q.maxDihedral, 90.0, 1e-9);
    EXPECT_NEAR(q.minFaceAngle, 45.0, 1e-9);
    EXPECT_NEAR(q.maxFaceAngle, 90.0, 1e-9);
    EXPECT_NEAR(q.edgeRatio, std::sqrt(2.0), 1e-12);
    // At corner (1,0,0): det 1 over edge lengths sqrt2 * 1 * sqrt2, times sqrt 2.
    EXPECT_NEAR(q.scaledJacobian, std::sqrt(2.0) / 2, 1e-12);
    // R = sqrt(3)/2 (centre (1/2,1/2,1/2)); r = 3V / area = 0.5 / (1.5 + sqrt(3)/2).
    const double R = std::sqrt(3.0) / 2, r = 0.5 / (1.5 + std::sqrt(3.0) / 2);
    EXPECT_NEAR(q.radiusRatio, R / (3 * r), 1e-12);
    EXPECT_NEAR(q.shapeFactor, (1.0 / 6.0) / (8 * R * R * R / (9 * std::sqrt(3.0))), 1e-12);  // 0.5
    EXPECT_NEAR(q.shapeFactor, 0.5, 1e-12);
}

TEST(ElementQuality, CubeAndShearedHexJacobians)
{
    const std::array<Vec3, 8> cube{
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
    ElementQuality q = hexQuality(cube);
    EXPECT_NEAR(q.volume, 1.0, 1e-15);
    EXPECT_NEAR(q.scaledJacobian, 1.0, 1e-15);
    EXPECT_NEAR(q.minDihedral, 90.0, 1e-9);
    EXPECT_NEAR(q.maxDihedral, 90.0, 1e-9);
    EXPECT_NEAR(q.minFaceAngle, 90.0, 1e-9);
    EXPECT_FALSE(isWarningElement(ElementShape::HEX, q) ||
        isStrictWarningElement(ElementShape::HEX, q) || isErrorElement(q));
    // The top face shifted by 1 along x: every corner's third edge is (1, 0, 1) / sqrt 2.
    std::array<Vec3, 8> sheared = cube;
    for (int i = 4; i < 8; ++i) sheared[i][0] += 1;
    q = hexQuality(sheared);
    EXPECT_NEAR(q.volume, 1.0, 1e-15);
    EXPECT_NEAR(q.scaledJacobian, 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(q.minFaceAngle, 45.0, 1e-9);
    EXPECT_NEAR(q.maxFaceAngle, 135.0, 1e-9);
    EXPECT_NEAR(q.minDihedral, 45.0, 1e-9);
    EXPECT_NEAR(q.edgeRatio, std::sqrt(2.0), 1e-12);
}

TEST(ElementQuality, IdealPyramidAndTheCutCellPyramid)
{
    const double h = 1 / std::sqrt(2.0);  // all eight edges of length 1
    ElementQuality q =
        pyramidQuality({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, h}}});
    EXPECT_NEAR(q.volume, h / 3, 1e-15);
    EXPECT_NEAR(q.scaledJacobian, 1.0, 1e-12);
    EXPECT_NEAR(q.minFaceAngle, 60.0, 1e-9);
    EXPECT_NEAR(q.maxFaceAngle, 90.0, 1e-9);
    EXPECT_NEAR(q.edgeRatio, 1.0, 1e-12);
    // Base corners' dihedral: arccos(1/sqrt 3); between neighbouring triangles: arccos(-1/3).
    EXPECT_NEAR(q.minDihedral, kRightTetDihedral, 1e-9);
    EXPECT_NEAR(q.maxDihedral, std::acos(-1.0 / 3.0) * 180 / M_PI, 1e-9);
    // A cut cell's face with the cell centre: base corners sqrt2 * 0.5 / (sqrt 3 / 2); apex 1.
    q = pyramidQuality({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.5}}});
    EXPECT_NEAR(q.scaledJacobian, std::sqrt(2.0) * 0.5 / (std::sqrt(3.0) / 2), 1e-12);
    EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-15);
}

TEST(ElementQuality, FlagsAnInvertedElementAndASliver)
{
    const ElementQuality inverted = tetQuality({{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}}});
    EXPECT_LT(inverted.volume, 0);
    EXPECT_TRUE(isErrorElement(inverted));
    // Four nearly coplanar points: fine angles and edges, almost no volume.
    const double eps = 1e-5;
    const ElementQuality sliver = tetQuality({{{0, 0, 0}, {1, 1, 0}, {0, 1, eps}, {1, 0, eps}}});
    EXPECT_GT(sliver.volume, 0);
    EXPECT_FALSE(isErrorElement(sliver));
    EXPECT_LT(sliver.shapeFactor, 1e-4);
    EXPECT_TRUE(isWarningElement(ElementShape::TET, sliver));
    EXPECT_TRUE(isStrictWarningElement(ElementShape::TET, sliver));
    EXPECT_GT(sliver.maxDihedral, 179.0);
    const ElementQuality good = tetQuality({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    EXPECT_FALSE(isWarningElement(ElementShape::TET, good));
    EXPECT_FALSE(isStrictWarningElement(ElementShape::TET, good));
    // A hex with one corner pushed through the opposite face: a negative corner Jacobian.
    std::array<Vec3, 8> bad{
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
    bad[6] = {0.2, 0.2, -0.5};
    EXPECT_TRUE(isErrorElement(hexQuality(bad)));
}

TEST(ElementQuality, WarningMarginIsBelowOneExactlyForWarnings)
{
    // By hand: the right tet's edge ratio sqrt 2 is its nearest limit (10 / sqrt 2 = 7.07; its
    // 45- and 90-degree face angles are 9x from theirs). Stretched to 20 along x, its edges
    // run from 1 to sqrt(401): a margin of at most 10 / sqrt(401).
    const ElementQuality right = tetQuality({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    EXPECT_NEAR(warningMargin(ElementShape::TET, right), 10.0 / std::sqrt(2.0), 1e-9);
    const ElementQuality needle = tetQuality({{{0, 0, 0}, {20, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    EXPECT_LE(warningMargin(ElementShape::TET, needle), 10.0 / std::sqrt(401.0) + 1e-12);
    EXPECT_TRUE(isWarningElement(ElementShape::TET, needle));
    // On many random tets, the margin and the criteria agree.
    std::uint64_t seed = 12345;
    auto next = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) / double(1ull << 53);
    };
    int warnings = 0;
    for (int n = 0; n < 20000; ++n) {
        std::array<Vec3, 4> p;
        const double squash = n % 3 == 0 ? 0.01 : 1.0;  // many flat ones
        for (auto& c : p) c = {next(), next(), squash * next()};
        const ElementQuality q = tetQuality(p);
        if (!(q.volume > 0)) continue;
        const bool warning = isWarningElement(ElementShape::TET, q);
        warnings += warning;
        EXPECT_EQ(warningMargin(ElementShape::TET, q) < 1.0, warning) << n;
    }
    EXPECT_GT(warnings, 1000);
}

TEST(ElementQuality, WarningCriteriaMeasuresAreTheSameBitsAsAll)
{
    // The relaxation scores candidate positions with TetMeasures::WARNING_CRITERIA; the mesh it
    // writes must not depend on that shortcut. Random tets, flat ones and ones with a
    // repeated corner among them.
    std::uint64_t seed = 2024;
    auto next = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) / double(1ull << 53) - 0.5;
    };
    const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    int degenerate = 0;
    for (int n = 0; n < 50000; ++n) {
        std::array<Vec3, 4> p;
        const double squash = n % 3 == 0 ? 1e-9 : 1.0;
        for (auto& c : p) c = {next(), next(), squash * next()};
        if (n % 7 == 0) p[3] = p[1];
        const ElementQuality all = tetQuality(p),
                             lean = tetQuality(p, TetMeasures::WARNING_CRITERIA);
        degenerate += all.volume == 0.0;
        EXPECT_TRUE(same(all.volume, lean.volume)) << n;
        EXPECT_TRUE(same(all.scaledJacobian, lean.scaledJacobian)) << n;
        EXPECT_TRUE(same(all.minFaceAngle, lean.minFaceAngle)) << n;
        EXPECT_TRUE(same(all.maxFaceAngle, lean.maxFaceAngle)) << n;
        EXPECT_TRUE(same(all.edgeRatio, lean.edgeRatio)) << n;
        EXPECT_TRUE(same(all.shapeFactor, lean.shapeFactor)) << n;
        EXPECT_EQ(
            isWarningElement(ElementShape::TET, all), isWarningElement(ElementShape::TET, lean))
            << n;
        EXPECT_TRUE(
            same(warningMargin(ElementShape::TET, all), warningMargin(ElementShape::TET, lean)))
            << n;
    }
    EXPECT_GT(degenerate, 1000);  // the branch without a circumsphere
}

}  // namespace
}  // namespace vdbmesh::test
