/// @file face_key.h
/// @brief A face's corner ids, sorted, as one 128-bit value: sorting and matching millions of
/// faces compares two integers rather than four (std::array's comparison calls memcmp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace vdbmesh::detail {

struct FaceKey
{
    std::uint64_t high = ~0ull, low = ~0ull;  // corners 0-1 and 2-3; a triangle's fourth is ~0u

    /// @brief The key of the face with `count` (3 or 4) corners `c`, in any order.
    static FaceKey of(std::array<std::uint32_t, 4> c, int count)
    {
        for (int i = count; i < 4; ++i) c[std::size_t(i)] = 0xffffffffu;
        std::sort(c.begin(), c.end());
        return {(std::uint64_t(c[0]) << 32) | c[1], (std::uint64_t(c[2]) << 32) | c[3]};
    }
    friend bool operator==(const FaceKey& a, const FaceKey& b)
    {
        return a.high == b.high && a.low == b.low;
    }
    friend bool operator!=(const FaceKey& a, const FaceKey& b) { return !(a == b); }
    friend bool operator<(const FaceKey& a, const FaceKey& b)
    {
        return a.high != b.high ? a.high < b.high : a.low < b.low;
    }
};

}  // namespace vdbmesh::detail
