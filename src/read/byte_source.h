/// @file byte_source.h
/// @brief The voxel bytes of an image file read in order from an offset, as stored or
/// inflated (zlib or gzip, told apart by their headers), through one bounded buffer: what
/// the MetaImage and NRRD checks count and the NRRD reader converts.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class ByteSource
{
public:
    /// @brief Opens `path` at byte `offset`; `compressed` inflates what follows.
    /// @throw InputError naming the file when it cannot be opened.
    ByteSource(const std::string& path, std::uint64_t offset, bool compressed);
    ~ByteSource();
    ByteSource(const ByteSource&) = delete;
    ByteSource& operator=(const ByteSource&) = delete;

    /// @brief Up to `n` next bytes into `out`; fewer only at the end of the data (or where a
    /// compressed stream is cut short or corrupt, which ends it too).
    std::size_t read(unsigned char* out, std::size_t n);

    /// @brief Skips up to `n` bytes; returns how many there were.
    std::uint64_t skip(std::uint64_t n);

private:
    std::FILE* file_ = nullptr;
    bool compressed_ = false;
    bool ended_ = false;
    z_stream zlib_{};
    std::vector<unsigned char> input_;
};

}  // namespace vdbmesh::detail
