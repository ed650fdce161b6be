// ExactSum (exact_sum.h): the same bits for any order and any split of the terms, the correctly
// rounded exact sum where plain summation loses it, and IEEE's answers for the special values.
#include "vdbmesh/util/exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace vdbmesh::test {
namespace {

double
sumOf(const std::vector<double>& terms)
{
    ExactSum s;
    for (double v : terms) s.add(v);
    return s.value();
}

bool
sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(ExactSum, CancelsWhatPlainSummationLoses)
{
    EXPECT_EQ(sumOf({1e16, 1.0, -1e16}), 1.0);
    EXPECT_EQ(sumOf({1e308, 1e308, -1e308}), 1e308);  // no overflow on the way
    // The doubles nearest 0.1, 0.2 and -0.3 add up to 2^-55 exactly (plainly: 2^-54).
    EXPECT_EQ(sumOf({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
    // 0.1 ten times is 1.0000000000000000555 exactly: 1.0 to nearest (plain summation: 0.9999999999999999).
    EXPECT_EQ(sumOf(std::vector<double>(10, 0.1)), 1.0);
    EXPECT_EQ(sumOf({std::ldexp(1.0, -1074), std::ldexp(1.0, -1074)}), std::ldexp(1.0, -1073));
    EXPECT_EQ(sumOf({}), 0.0);
    EXPECT_EQ(sumOf({-2.5, -0.25}), -2.75);
    // Ties to even: 1 + 2^-53 lies halfway between 1 and its successor.
    EXPECT_EQ(sumOf({1.0, std::ldexp(1.0, -53)}), 1.0);
    EXPECT_EQ(sumOf({1.0, std::ldexp(1.0, -53), std::ldexp(1.0, -200)}),
        std::nextafter(1.0, 2.0));  // just past halfway: up
}

TEST(ExactSum, GivesTheExactSumOfTermsAnIntegerSumCanCheck)
{
    // Multiples of 2^-30 below 2^20: their sum in units of 2^-30 is an exact int64, and the
    // double nearest to it is the answer.
    std::mt19937_64 rng(17);
    for (int round = 0; round < 50; ++round) {
        std::vector<double> terms;
        std::int64_t units = 0;
        for (int i = 0; i < 1000; ++i) {
            const std::int64_t u =
                std::int64_t(rng() % (std::uint64_t(1) << 50)) - (std::int64_t(1) << 49);
            units += u;
            terms.push_back(std::ldexp(double(u), -30));
        }
        EXPECT_EQ(sumOf(terms), std::ldexp(double(units), -30)) << round;
    }
}

TEST(ExactSum, SameBitsForAnyOrderAndAnySplit)
{
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> terms;
    for (int i = 0; i < 20000; ++i)
        terms.push_back(unit(rng) * std::pow(10.0, double(int(rng() % 40) - 20)));
    const double reference = sumOf(terms);
    double plainForward = 0, plainBackward = 0;
    for (double v : terms) plainForward += v;
    for (auto it = terms.rbegin(); it != terms.rend(); ++it) plainBackward += *it;
    EXPECT_FALSE(sameBits(plainForward, plainBackward));  // the order shows in a plain sum
    for (int round = 0; round < 10; ++round) {
        std::shuffle(terms.begin(), terms.end(), rng);
        // Split into parts at random places, summed alone, merged in a random order.
        std::vector<ExactSum> parts(1 + rng() % 7);
        for (double v : terms) parts[rng() % parts.size()].add(v);
        std::shuffle(parts.begin(), parts.end(), rng);
        ExactSum whole;
        for (const auto& p : parts) whole.add(p);
        EXPECT_TRUE(sameBits(whole.value(), reference)) << round;
        EXPECT_TRUE(sameBits(sumOf(terms), reference)) << round;
    }
}

TEST(ExactSum, SpecialValuesAsIeeeAdditionGivesThem)
{
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(sumOf({1.0, inf}), inf);
    EXPECT_EQ(sumOf({-inf, 5.0}), -inf);
    EXPECT_TRUE(std::isnan(sumOf({inf, -inf})));
    EXPECT_TRUE(std::isnan(sumOf({1.0, std::numeric_limits<double>::quiet_NaN()})));
    EXPECT_EQ(sumOf({std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}), inf);
    EXPECT_EQ(sumOf({-0.0}), 0.0);
}

TEST(ExactSum, ManyLargeTermsRoundOnceLikeTheirProduct)
{
    // Three million copies of a term with every mantissa bit set, near the top of the range:
    // the exact sum is the exact product, which IEEE multiplication rounds once as well.
    ExactSum s;
    const double big = std::ldexp(1.0, 1000) * (2.0 - std::ldexp(1.0, -52));
    for (int i = 0; i < 3000000; ++i) s.add(big);
    EXPECT_EQ(s.value(), big * 3000000.0);
}

}  // namespace
}  // namespace vdbmesh::test
