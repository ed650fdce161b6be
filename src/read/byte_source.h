/// @file byte_source.h
/// @brief The voxel bytes of an image file read in order from an offset, as stored or
/// inflated (zlib or gzip, told apart by their headers), through one bounded buffer: what
/// the MetaImage and NRRD checks count and their slice readers convert; and the bytes of data
/// split evenly among several files, read across them in order.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <functional>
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

/// @brief The data of an image split evenly among `files` files (one, for most images), each
/// opened only when the one before is used up.
class ChainedBytes
{
public:
    /// @param open the bytes of file `index`, from where its data begin.
    ChainedBytes(std::size_t files, std::uint64_t perFile,
        std::function<std::unique_ptr<ByteSource>(std::size_t index)> open);

    /// @brief The next `n` bytes into `out`; false when the data end first, and then
    /// shortFile() holds only foundInShortFile() of the bytes it must.
    bool read(unsigned char* out, std::size_t n);
    std::size_t shortFile() const { return next_ - 1; }
    std::uint64_t foundInShortFile() const { return perFile_ - leftInFile_; }

private:
    std::size_t files_;
    std::uint64_t perFile_;
    std::function<std::unique_ptr<ByteSource>(std::size_t)> open_;
    std::size_t next_ = 0;
    std::unique_ptr<ByteSource> source_;
    std::uint64_t leftInFile_ = 0;
};

}  // namespace vdbmesh::detail
