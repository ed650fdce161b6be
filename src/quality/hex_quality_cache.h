/// @file hex_quality_cache.h
/// @brief hexQuality() remembered: most hexes of a voxel mesh are the same box, and measuring
/// each again was a third of the quality summary.
#pragma once

#include "vdbmesh/quality/element_quality.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>

namespace vdbmesh::detail {

/// @brief hexQuality() looked up by the difference vectors it is computed from. Every measure
/// hexQuality() takes is a function of corner differences alone: the seven from corner 0 (the
/// volume's six tets) and the twelve edges (Jacobians, dihedrals, face angles, edge ratio; an
/// edge taken the other way is the exact negation). Two hexes whose 16 difference vectors have
/// the same bits therefore have the same measures to the bit, wherever they lie; a cached
/// answer is the computed one. On a lattice with exactly representable spacing every unmoved
/// hex is one entry; on an oblique one nearly none repeat, and a cache that finds few hits
/// stops looking (the answers are the same either way, so when it stops does not matter).
class HexQualityCache
{
public:
    HexQualityCache() : mEntries(new Entry[kSlots]) {}

    ElementQuality quality(const std::array<Vec3, 8>& p)
    {
        if (mGivenUp) return hexQuality(p);
        Key key;
        std::size_t k = 0;
        const auto put = [&](int to, int from) {
            for (int a = 0; a < 3; ++a) key[k++] = p[std::size_t(to)][a] - p[std::size_t(from)][a];
        };
        for (int j = 1; j < 8; ++j) put(j, 0);
        for (const auto& e : kEdgesAwayFromCorner0) put(e[1], e[0]);
        std::uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (double d : key) {
            std::uint64_t bits;
            std::memcpy(&bits, &d, sizeof bits);
            h = (h ^ bits) * 0xbf58476d1ce4e5b9ULL;
        }
        Entry& slot = mEntries[(h >> 40) % kSlots];
        ++mLookups;
        if (slot.used && std::memcmp(slot.key.data(), key.data(), sizeof key) == 0) {
            ++mHits;
            return slot.quality;
        }
        if (mLookups == kTrial && mHits * 4 < kTrial) mGivenUp = true;
        slot.used = true;
        slot.key = key;
        slot.quality = hexQuality(p);
        return slot.quality;
    }

    /// @brief Answers that came from the cache.
    std::uint64_t hits() const { return mHits; }

private:
    using Key = std::array<double, 48>;
    struct Entry
    {
        Key key{};
        ElementQuality quality;
        bool used = false;
    };
    static constexpr std::size_t kSlots = 256;
    static constexpr std::uint64_t kTrial = 2048;
    /// The nine hex edges (ABAQUS C3D8 order) that do not start at corner 0.
    static constexpr int kEdgesAwayFromCorner0[9][2] = {
        {1, 2}, {2, 3}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::unique_ptr<Entry[]> mEntries;
    std::uint64_t mLookups = 0, mHits = 0;
    bool mGivenUp = false;
};

}  // namespace vdbmesh::detail
