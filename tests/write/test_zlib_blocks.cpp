// The compressed .vtu's blocks (vtu_compression.h) made from an array appended in pieces: the
// same bytes as the array compressed at once, whatever the pieces' sizes and however many
// blocks are compressed together, and they inflate back to the array.
#include "write/vtu_compression.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

namespace vdbmesh::test {
namespace {

using detail::kZlibBlockBytes;

// Mesh-like bytes: runs of small integers, some noise, so that blocks differ in packed size.
std::string
arrayOf(std::uint64_t bytes, unsigned seed)
{
    std::mt19937 random(seed);
    std::string values(bytes, '\0');
    for (std::uint64_t i = 0; i < bytes; ++i)
        values[i] = char((i / 64) % 7 + (random() % 16 == 0 ? random() % 256 : 0));
    return values;
}

TEST(ZlibBlocks, PiecesAndGroupsGiveTheBytesOfTheWholeArray)
{
    std::mt19937 random(5);
    for (const std::uint64_t bytes :
        {std::uint64_t(0), std::uint64_t(1000), 3 * kZlibBlockBytes, 7 * kZlibBlockBytes + 12345}) {
        const std::string values = arrayOf(bytes, unsigned(bytes));
        const std::string whole = detail::zlibBlocks(values.data(), bytes);
        for (const std::uint64_t group : {1, 2, 3}) {
            std::string body;
            detail::ZlibBlockWriter writer([&](const std::string& b) { body += b; }, group);
            // Pieces from a byte to past a group, so that blocks run across them and some
            // groups are compressed straight from a piece.
            for (std::uint64_t at = 0; at < bytes;) {
                const std::uint64_t piece = std::min<std::uint64_t>(bytes - at,
                    random() % 3 == 0 ? random() % 100 + 1
                                      : random() % ((group + 1) * kZlibBlockBytes));
                writer.append(values.data() + at, piece);
                at += piece;
            }
            const std::string pieced = writer.finish() + body;
            EXPECT_TRUE(pieced == whole) << bytes << " bytes in groups of " << group;
        }
        EXPECT_EQ(
            detail::inflateZlibBlocks(whole.data(), whole.size(), 8, bytes + 1, "test"), values)
            << bytes << " bytes";
    }
}

}  // namespace
}  // namespace vdbmesh::test
