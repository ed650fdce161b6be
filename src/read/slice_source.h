/// @file slice_source.h
/// @brief A scan's voxels one z-slice at a time, as the floats ITK's reader would give for
/// the whole image: what streamScan() reads from, whatever the format (NIfTI, MetaImage,
/// NRRD, a DICOM series).
#pragma once

#include "vdbmesh/read/image_io.h"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>

namespace vdbmesh::detail {

class SliceSource
{
public:
    virtual ~SliceSource() = default;

    /// @brief The next slice, nx * ny values, x fastest. Values are not checked for NaN or
    /// infinity here: the caller's own pass over every voxel does that (stream_scan.cpp), on
    /// the threads, rather than this serial reader a second time.
    /// @throw InputError naming the file: data truncated (with the bytes expected and found)
    /// or undecodable.
    virtual void readSlice(float* out) = 0;
};

/// @brief The slices of an image already read whole (a DICOM multi-frame file, say): for a
/// scan only ITK can read, so that streamScan() still takes every input.
class DenseSlices : public SliceSource
{
public:
    explicit DenseSlices(DenseImage image) : image_(std::move(image)) {}

    void readSlice(float* out) override
    {
        const std::size_t slice = std::size_t(image_.dims[0]) * std::size_t(image_.dims[1]);
        std::copy_n(image_.values.data() + slice * next_++, slice, out);
    }

private:
    DenseImage image_;
    std::size_t next_ = 0;
};

/// @brief Whether openImageSlices() can read the file `path` slice by slice: a NIfTI,
/// MetaImage or NRRD file whose voxel type, scaling and layout its own reader converts as
/// ITK's does. Reads the header only.
/// @throw InputError naming the file when its header is broken.
bool hasImageSlices(const std::string& path);

/// @brief The slices of the image file `path`, after the checks of readImageHeader(path,
/// heldSlices), which fill `header`; null when its format or voxel type is only read whole
/// (readImage). The data of a compressed MetaImage or gzip NRRD are counted as they are read.
/// @throw InputError naming the file, as readImageHeader() does.
std::unique_ptr<SliceSource> openImageSlices(
    const std::string& path, std::size_t heldSlices, ImageHeader& header);

}  // namespace vdbmesh::detail
