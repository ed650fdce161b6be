#include "util/spill_file.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

namespace vdbmesh::detail {

namespace {

// Large transfers in pieces: one pwrite/pread moves at most ~2 GiB on Linux.
constexpr std::uint64_t kPiece = std::uint64_t(1) << 30;

[[noreturn]] void
fail(const std::string& directory, const char* what, int error)
{
    throw OutputError(directory + ": cannot " + what + " the slabs' scratch file there (" +
        std::strerror(error) + ")");
}

}  // namespace

SpillFile::SpillFile(const std::string& directory)
    : mDirectory(directory.empty() ? std::filesystem::temp_directory_path().string() : directory)
{
    std::string name = (std::filesystem::path(mDirectory) / ".vdbmesh-slabs-XXXXXX").string();
    mFd = ::mkstemp(name.data());
    if (mFd < 0) fail(mDirectory, "make", errno);
    ::unlink(name.c_str());  // the open descriptor keeps it until the process lets go
}

SpillFile::~SpillFile()
{
    if (mFd >= 0) ::close(mFd);
}

SpillFile::Span
SpillFile::write(const void* data, std::uint64_t bytes)
{
    const Span span{mSize, bytes};
    const char* from = static_cast<const char*>(data);
    for (std::uint64_t done = 0; done < bytes;) {
        const ssize_t n =
            ::pwrite(mFd, from + done, std::min(kPiece, bytes - done), off_t(span.offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(mDirectory, "write", n < 0 ? errno : ENOSPC);
        done += std::uint64_t(n);
    }
    mSize += bytes;
    return span;
}

void
SpillFile::read(const Span& span, void* to) const
{
    char* into = static_cast<char*>(to);
    for (std::uint64_t done = 0; done < span.bytes;) {
        const ssize_t n = ::pread(
            mFd, into + done, std::min(kPiece, span.bytes - done), off_t(span.offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(mDirectory, "read", n < 0 ? errno : EIO);
        done += std::uint64_t(n);
    }
}

}  // namespace vdbmesh::detail
