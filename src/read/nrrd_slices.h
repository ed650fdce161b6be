/// @file nrrd_slices.h
/// @brief An NRRD file's voxels one z-slice at a time, as the floats ITK's reader would give:
/// raw or gzip, attached or in detached data files (one, a list or a numbered pattern), either
/// byte order. For the headers ITK refuses (nrrd_header.h).
#pragma once

#include "read/byte_source.h"
#include "read/nrrd_header.h"

#include <memory>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class NrrdSliceReader
{
public:
    /// @brief `header` as readNrrdHeader(path) gave it, its data checked by checkNrrdData().
    NrrdSliceReader(const std::string& path, NrrdHeader header);

    /// @brief False for encodings and types this does not convert (left to ITK).
    bool convertible() const;

    /// @brief The next slice, sizes[0] * sizes[1] values, x fastest.
    /// @throw InputError naming the file: data truncated.
    void readSlice(float* out);

private:
    void openFile(std::size_t index);

    std::string path_;
    NrrdHeader header_;
    std::size_t nextFile_ = 0;
    std::unique_ptr<ByteSource> source_;
    std::uint64_t leftInFile_ = 0;
    std::vector<unsigned char> raw_;
};

}  // namespace vdbmesh::detail
