#include "read/nrrd_slices.h"

#include "read/stored_value.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cstring>

namespace vdbmesh::detail {

namespace {

template<typename T>
void
convert(const unsigned char* raw, std::size_t n, bool swapped, float* out)
{
    for (std::size_t i = 0; i < n; ++i)  // as ITK's ConvertPixelBuffer
        out[i] = static_cast<float>(storedValue<T>(raw, i * sizeof(T), swapped));
}

bool
hostIsBigEndian()
{
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
}

}  // namespace

NrrdSliceReader::NrrdSliceReader(const std::string& path, NrrdHeader header)
    : path_(path), header_(std::move(header))
{}

bool
NrrdSliceReader::convertible() const
{
    return header_.typeBytes > 0 && (header_.encoding == "raw" || header_.encoding == "gzip") &&
        header_.voxels() > 0 && header_.dataBytes() % header_.dataFiles.size() == 0;
}

void
NrrdSliceReader::openFile(std::size_t index)
{
    const std::string& data = header_.dataFiles[index];
    const bool gzip = header_.encoding == "gzip";
    const std::uint64_t perFile = header_.dataBytes() / header_.dataFiles.size();
    const std::uint64_t start = nrrdDataStart(path_, header_, data);
    source_ = std::make_unique<ByteSource>(data, start, gzip);
    if (gzip) source_->skip(std::uint64_t(std::max<long long>(header_.byteSkip, 0)));
    leftInFile_ = perFile;
}

void
NrrdSliceReader::readSlice(float* out)
{
    const std::size_t n = std::size_t(header_.sizes[0] * header_.sizes[1]);
    raw_.resize(n * header_.typeBytes);
    std::size_t got = 0;
    while (got < raw_.size()) {
        if (leftInFile_ == 0) {
            if (nextFile_ >= header_.dataFiles.size()) break;
            openFile(nextFile_++);
        }
        const std::size_t want =
            std::size_t(std::min<std::uint64_t>(raw_.size() - got, leftInFile_));
        const std::size_t read = source_->read(raw_.data() + got, want);
        got += read;
        leftInFile_ -= read;
        if (read < want) break;
    }
    if (got < raw_.size())
        throw InputError(path_ + ": ends before its voxel data does (truncated)");
    const bool swapped = header_.typeBytes > 1 && header_.bigEndian != hostIsBigEndian();
    const unsigned char* r = raw_.data();
    const auto& h = header_;
    if (h.isFloat) {
        if (h.typeBytes == 4)
            convert<float>(r, n, swapped, out);
        else
            convert<double>(r, n, swapped, out);
    } else if (h.isSigned) {
        if (h.typeBytes == 1)
            convert<std::int8_t>(r, n, swapped, out);
        else if (h.typeBytes == 2)
            convert<std::int16_t>(r, n, swapped, out);
        else
            convert<std::int32_t>(r, n, swapped, out);
    } else {
        if (h.typeBytes == 1)
            convert<std::uint8_t>(r, n, swapped, out);
        else if (h.typeBytes == 2)
            convert<std::uint16_t>(r, n, swapped, out);
        else
            convert<std::uint32_t>(r, n, swapped, out);
    }
}

}  // namespace vdbmesh::detail
