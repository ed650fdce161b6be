/// @file nrrd_slices.h
/// @brief An NRRD file's voxels one z-slice at a time, as the floats ITK's reader would give:
/// raw or gzip, attached or in detached data files (one, a list or a numbered pattern), either
/// byte order. For streamScan(), and for the headers ITK refuses (nrrd_header.h).
#pragma once

#include "read/byte_source.h"
#include "read/nrrd_header.h"
#include "read/slice_source.h"
#include "read/stored_value.h"

#include <memory>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class NrrdSliceReader : public SliceSource
{
public:
    /// @brief `header` as readNrrdHeader(path) gave it, its data checked by checkNrrdData().
    NrrdSliceReader(const std::string& path, NrrdHeader header);
    NrrdSliceReader(const NrrdSliceReader&) = delete;  // bytes_ opens files through `this`
    NrrdSliceReader& operator=(const NrrdSliceReader&) = delete;

    /// @brief False for encodings and types this does not convert (left to ITK).
    bool convertible() const;
    /// @brief The image's sizes without its one-sample axes that are not in space (`none` in
    /// `space directions`: a scalar's list or time axis, which ITK drops too); the slices are
    /// the first two. Fewer than 3 when the image is not a volume.
    const std::vector<std::uint64_t>& dims() const { return dims_; }

    void readSlice(float* out) override;

private:
    std::string path_;
    NrrdHeader header_;
    StoredType type_;
    std::vector<std::uint64_t> dims_;
    ChainedBytes bytes_;
    std::vector<unsigned char> raw_;
};

}  // namespace vdbmesh::detail
