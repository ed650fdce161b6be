// The hex quality cache (hex_quality_cache.h) answers exactly what hexQuality() computes, to the
// bit, for lattice boxes anywhere, moved and inverted hexes, oblique lattices and degenerate
// hexes; and on a lattice with exact spacing it answers every box after the first from memory.
#include "quality/hex_quality_cache.h"

#include "vdbmesh/quality/element_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace vdbmesh::test {
namespace {

using Hex = std::array<Vec3, 8>;

// The box of cell (i, j, k) on a lattice: origin + (index) * spacing, rotated by `angle` about z.
Hex
latticeHex(const Vec3& origin, const Vec3& spacing, int i, int j, int k, double angle = 0)
{
    // ABAQUS C3D8 order: the bottom face counter-clockwise, then the top.
    const int corner[8][3] = {
        {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    Hex h;
    for (int c = 0; c < 8; ++c) {
        const double x = (i + corner[c][0]) * spacing[0], y = (j + corner[c][1]) * spacing[1],
                     z = (k + corner[c][2]) * spacing[2];
        h[std::size_t(c)] = {origin[0] + std::cos(angle) * x - std::sin(angle) * y,
            origin[1] + std::sin(angle) * x + std::cos(angle) * y, origin[2] + z};
    }
    return h;
}

bool
sameBits(const ElementQuality& a, const ElementQuality& b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(HexQualityCache, AnswersWhatHexQualityComputesToTheBit)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    for (const double angle : {0.0, 0.3}) {
        detail::HexQualityCache cache;
        std::size_t n = 0;
        for (int k = 0; k < 6; ++k) {
            for (int j = 0; j < 12; ++j) {
                for (int i = 0; i < 40; ++i, ++n) {
                    Hex h = latticeHex({-120.7, 33.1, -800.3}, {0.664, 0.664, 1.0}, i, j, k, angle);
                    if (n % 7 == 0) {
                        for (auto& p : h) {
                            for (double& c : p) c += jitter(rng);  // moved corners
                        }
                    }
                    if (n % 11 == 0) std::swap(h[0], h[6]);  // inverted
                    if (n % 13 == 0) h[3] = h[2];            // degenerate
                    ASSERT_TRUE(sameBits(cache.quality(h), hexQuality(h)))
                        << "hex " << n << ", angle " << angle;
                }
            }
        }
        if (angle == 0) {
            EXPECT_GT(cache.hits(), n / 2) << "the boxes repeat";
        }
    }
}

TEST(HexQualityCache, EveryBoxOfAnExactLatticeAfterTheFirstComesFromMemory)
{
    detail::HexQualityCache cache;
    std::size_t n = 0;
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 30; ++j) {
            for (int i = 0; i < 30; ++i, ++n) {
                const Hex h = latticeHex({-40.0, 16.5, 2.25}, {0.3125, 0.3125, 0.15625}, i, j, k);
                ASSERT_TRUE(sameBits(cache.quality(h), hexQuality(h))) << "hex " << n;
            }
        }
    }
    EXPECT_EQ(cache.hits(), n - 1);
}

}  // namespace
}  // namespace vdbmesh::test
