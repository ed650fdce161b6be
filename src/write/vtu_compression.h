/// @file vtu_compression.h
/// @brief VTK XML's zlib-compressed appended arrays (vtkZLibDataCompressor): a header of
/// UInt64s [blocks, block size, last block's size, each block's compressed size], then the
/// blocks, each deflated on its own. Blocks are compressed in parallel; the bytes never
/// depend on the threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vdbmesh::detail {

/// The uncompressed size of a block (the last one of an array may be shorter).
constexpr std::uint64_t kZlibBlockBytes = 1 << 20;

/// @brief One compressed appended array made from pieces appended in order: its blocks run
/// across the pieces' borders, and each block is handed to `sink` in order as soon as a group
/// of them is compressed, so that the array need never be in memory whole.
class ZlibBlockWriter
{
public:
    using Sink = std::function<void(const std::string& packedBlock)>;

    /// `groupBlocks` blocks are compressed together, in parallel: the bytes never depend on it.
    explicit ZlibBlockWriter(Sink sink, std::uint64_t groupBlocks = 64)
        : mSink(std::move(sink)), mGroupBytes(groupBlocks * kZlibBlockBytes)
    {}

    void append(const char* data, std::uint64_t bytes);

    /// @brief Compresses what is left; the array's header, which goes before its blocks.
    std::string finish();

private:
    // Compresses `bytes` from `data` into blocks: whole ones but at the array's end.
    void compress(const char* data, std::uint64_t bytes);

    Sink mSink;
    std::uint64_t mGroupBytes;
    std::string mPending;  // less than a group of blocks, waiting for more
    std::uint64_t mBytes = 0;
    std::vector<std::uint64_t> mPackedSizes;
};

/// @brief `bytes` bytes at `data` as one compressed appended array, header included.
std::string zlibBlocks(const char* data, std::uint64_t bytes);

/// @brief The inverse: the array at `data` (at most `available` bytes of file after it), its
/// header of `headerBytes` (4 or 8) integers. Memory is bounded by the data present (deflate
/// expands at most 1032:1) and by `maxBytes`. @throw InputError naming `path` when the header
/// does not fit the file, a block does not inflate to its stated size, or a size is beyond
/// those bounds.
std::string inflateZlibBlocks(const char* data, std::uint64_t available, int headerBytes,
    std::uint64_t maxBytes, const std::string& path);

}  // namespace vdbmesh::detail
