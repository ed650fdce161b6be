#include "vdbmesh/util/exact_sum.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace vdbmesh {

void
ExactSum::add(double v)
{
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int exponent = int((bits >> 52) & 0x7ff);
    std::uint64_t mantissa = bits & ((std::uint64_t(1) << 52) - 1);
    const bool negative = bits >> 63;
    if (exponent == 0x7ff) {
        if (mantissa)
            ++mNaNs;
        else
            ++(negative ? mNegativeInfinities : mPositiveInfinities);
        return;
    }
    // v = mantissa * 2^(shift - 1074); subnormals (exponent 0) share the smallest normals' shift.
    int shift = exponent - 1;
    if (exponent == 0)
        shift = 0;
    else
        mantissa |= std::uint64_t(1) << 52;
    if (mantissa == 0) return;
    // The mantissa shifted into place spans three digits (53 + 31 bits at most).
    const int word = shift / kDigitBits, bit = shift % kDigitBits;
    const std::uint64_t mask = (std::uint64_t(1) << kDigitBits) - 1;
    const std::uint64_t low = mantissa << bit, high = bit ? mantissa >> (64 - bit) : 0;
    const std::int64_t digits[3] = {
        std::int64_t(low & mask), std::int64_t(low >> kDigitBits), std::int64_t(high)};
    for (int k = 0; k < 3; ++k) mWords[std::size_t(word + k)] += negative ? -digits[k] : digits[k];
    if (++mSinceCarry == kCarryEvery) carry();
}

void
ExactSum::add(const ExactSum& other)
{
    ExactSum o = other;
    o.carry();
    carry();
    for (int k = 0; k < kWords; ++k) mWords[std::size_t(k)] += o.mWords[std::size_t(k)];
    carry();
    mPositiveInfinities += o.mPositiveInfinities;
    mNegativeInfinities += o.mNegativeInfinities;
    mNaNs += o.mNaNs;
}

void
ExactSum::carry()
{
    // Every word but the top into [0, 2^32); the top keeps the sign. The result is the one
    // representation of the integer, whatever the order of the terms was.
    for (int k = 0; k + 1 < kWords; ++k) {
        const std::int64_t c = mWords[std::size_t(k)] >> kDigitBits;  // floor division
        mWords[std::size_t(k)] -= c * (std::int64_t(1) << kDigitBits);
        mWords[std::size_t(k + 1)] += c;
    }
    mSinceCarry = 0;
}

double
ExactSum::value() const
{
    if (mNaNs || (mPositiveInfinities && mNegativeInfinities))
        return std::numeric_limits<double>::quiet_NaN();
    if (mPositiveInfinities) return std::numeric_limits<double>::infinity();
    if (mNegativeInfinities) return -std::numeric_limits<double>::infinity();
    ExactSum s = *this;
    s.carry();
    const bool negative = s.mWords[kWords - 1] < 0;
    if (negative) {  // the magnitude: the two's complement over the digits
        for (auto& w : s.mWords) w = -w;
        s.carry();
    }
    int top = kWords - 1;
    while (top >= 0 && s.mWords[std::size_t(top)] == 0) --top;
    if (top < 0) return 0.0;
    // The 64 bits from the leading one down, and a sticky bit for any below them, round like
    // the whole integer: one rounding, to nearest, in the conversion to double.
    const auto digit = [&](int k) {
        return k >= 0 ? std::uint64_t(s.mWords[std::size_t(k)]) : std::uint64_t(0);
    };
    int lead = 0;  // leading zeros of the top digit
    while (!(digit(top) & (std::uint64_t(1) << (kDigitBits - 1 - lead)))) ++lead;
    std::uint64_t m = (digit(top) << (kDigitBits + lead)) | (digit(top - 1) << lead);
    bool sticky = false;
    if (lead > 0) {
        m |= digit(top - 2) >> (kDigitBits - lead);
        sticky = (digit(top - 2) & ((std::uint64_t(1) << (kDigitBits - lead)) - 1)) != 0;
    } else {
        sticky = digit(top - 2) != 0;
    }
    for (int k = 0; k < top - 2; ++k) sticky = sticky || s.mWords[std::size_t(k)] != 0;
    const int leadingBit = kDigitBits * top + kDigitBits - 1 - lead;
    const double magnitude =
        std::ldexp(static_cast<double>(m | std::uint64_t(sticky)), leadingBit - 63 - 1074);
    return negative ? -magnitude : magnitude;
}

}  // namespace vdbmesh
