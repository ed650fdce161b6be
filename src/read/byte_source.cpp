#include "read/byte_source.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>

namespace vdbmesh::detail {

ByteSource::ByteSource(const std::string& path, std::uint64_t offset, bool compressed)
    : file_(std::fopen(path.c_str(), "rb")), compressed_(compressed)
{
    if (!file_) throw InputError(path + ": cannot open for reading");
    if (offset > std::uint64_t(INT64_MAX) || fseeko(file_, off_t(offset), SEEK_SET) != 0)
        ended_ = true;
    // 15 + 32: a zlib or a gzip stream, whichever its first bytes say.
    if (compressed_) {
        input_.resize(1 << 16);
        if (inflateInit2(&zlib_, 15 + 32) != Z_OK) ended_ = true;
    }
}

ByteSource::~ByteSource()
{
    if (compressed_) inflateEnd(&zlib_);
    std::fclose(file_);
}

std::size_t
ByteSource::read(unsigned char* out, std::size_t n)
{
    if (ended_ || n == 0) return 0;
    if (!compressed_) {
        const std::size_t got = std::fread(out, 1, n, file_);
        if (got < n) ended_ = true;
        return got;
    }
    std::size_t got = 0;
    while (got < n && !ended_) {
        if (zlib_.avail_in == 0) {
            zlib_.avail_in = unsigned(std::fread(input_.data(), 1, input_.size(), file_));
            zlib_.next_in = input_.data();
            if (zlib_.avail_in == 0) {
                ended_ = true;
                break;
            }
        }
        const std::size_t want = std::min<std::size_t>(n - got, 1u << 30);
        zlib_.next_out = out + got;
        zlib_.avail_out = unsigned(want);
        const int status = inflate(&zlib_, Z_NO_FLUSH);
        got += want - zlib_.avail_out;
        if (status != Z_OK) ended_ = true;  // the end of the stream, or an error in it
    }
    return got;
}

std::uint64_t
ByteSource::skip(std::uint64_t n)
{
    std::vector<unsigned char> scratch(std::size_t(std::min<std::uint64_t>(n, 1 << 16)));
    std::uint64_t done = 0;
    while (done < n) {
        const std::size_t want = std::size_t(std::min<std::uint64_t>(scratch.size(), n - done));
        const std::size_t got = read(scratch.data(), want);
        done += got;
        if (got < want) break;
    }
    return done;
}

ChainedBytes::ChainedBytes(std::size_t files, std::uint64_t perFile,
    std::function<std::unique_ptr<ByteSource>(std::size_t)> open)
    : files_(files), perFile_(perFile), open_(std::move(open))
{}

bool
ChainedBytes::read(unsigned char* out, std::size_t n)
{
    std::size_t got = 0;
    while (got < n) {
        if (leftInFile_ == 0) {
            if (next_ >= files_) return false;
            source_ = open_(next_++);
            leftInFile_ = perFile_;
        }
        const std::size_t want = std::size_t(std::min<std::uint64_t>(n - got, leftInFile_));
        const std::size_t read = source_->read(out + got, want);
        got += read;
        leftInFile_ -= read;
        if (read < want) return false;
    }
    return true;
}

}  // namespace vdbmesh::detail
