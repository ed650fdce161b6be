/// @file vtu_compression.h
/// @brief VTK XML's zlib-compressed appended arrays (vtkZLibDataCompressor): a header of
/// UInt64s [blocks, block size, last block's size, each block's compressed size], then the
/// blocks, each deflated on its own. Blocks are compressed in parallel; the bytes never
/// depend on the threads.
#pragma once

#include <cstdint>
#include <string>

namespace vdbmesh::detail {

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
