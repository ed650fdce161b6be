/// @file exact_sum.h
/// @brief A sum of doubles whose result does not depend on the order of its terms: each term
/// is added exactly into a fixed-point accumulator that spans every finite double (a Kulisch
/// accumulator), so that any order, and any split into partial sums merged in any order, gives
/// the same bits. The ids of nodes and elements, the thread count and (for the slab and MPI
/// work) the split of the grid then cannot change a reported sum or mean.
#pragma once

#include <array>
#include <cstdint>

namespace vdbmesh {

class ExactSum
{
public:
    /// @brief Adds v exactly (infinities and NaN are counted apart and decide the value).
    void add(double v);

    /// @brief Adds another sum exactly.
    void add(const ExactSum& other);

    /// @brief The exact sum rounded once to the nearest double (ties to even); +-inf past the
    /// largest double; NaN if a term was NaN or both infinities came in.
    double value() const;

private:
    // Bit i of the fixed-point integer weighs 2^(i - 1074), the smallest subnormal's weight.
    // 32-bit digits in 64-bit words leave room for 2^30 terms before the carries must move.
    static constexpr int kDigitBits = 32;
    static constexpr int kWords = 2048 / kDigitBits + 4;  // 2046 bits of doubles, then headroom
    static constexpr std::uint32_t kCarryEvery = 1u << 30;

    void carry();

    std::array<std::int64_t, kWords> mWords{};
    std::uint32_t mSinceCarry = 0;
    std::uint64_t mPositiveInfinities = 0, mNegativeInfinities = 0, mNaNs = 0;
};

}  // namespace vdbmesh
