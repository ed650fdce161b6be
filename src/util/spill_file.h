// A scratch file for arrays that wait on disk rather than in memory (the slabs' finished parts
// while the next slab is meshed): created in a directory, unlinked at once, so that nothing is
// left behind whatever ends the process; written at its end, read back at any offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class SpillFile
{
public:
    /// @throw OutputError naming `directory` when no file can be made there.
    explicit SpillFile(const std::string& directory);
    ~SpillFile();
    SpillFile(const SpillFile&) = delete;
    SpillFile& operator=(const SpillFile&) = delete;

    /// Where a written array is: its offset and size in bytes.
    struct Span
    {
        std::uint64_t offset = 0, bytes = 0;
    };

    /// @brief Appends `bytes` bytes from `data`.
    /// @throw OutputError (a full disk, a write error).
    Span write(const void* data, std::uint64_t bytes);

    template<typename T>
    Span write(const T* data, std::uint64_t count)
    {
        return write(static_cast<const void*>(data), count * sizeof(T));
    }

    /// @brief Reads `span` back into `to`.
    /// @throw OutputError on a read error or a short file.
    void read(const Span& span, void* to) const;

    std::uint64_t size() const { return mSize; }
    const std::string& directory() const { return mDirectory; }

private:
    std::string mDirectory;
    int mFd = -1;
    std::uint64_t mSize = 0;
};

}  // namespace vdbmesh::detail
