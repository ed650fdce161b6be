/// @file metaimage_slices.h
/// @brief A MetaImage's voxels one z-slice at a time, as the floats ITK's reader would give:
/// attached or in detached data files (one, a LIST or a pattern of slice files), raw or
/// zlib-compressed (one data stream), either byte order. ITK 5.2's MetaImageIO can stream
/// uncompressed data by regions, but a compressed file is inflated whole, and the whole
/// image is what ImageFileReader allocates unless the pipeline asks for less.
#pragma once

#include "read/byte_source.h"
#include "read/metaimage_header.h"
#include "read/slice_source.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class MetaImageSliceReader : public SliceSource
{
public:
    /// @brief `header` as readMetaImageHeader(path) gave it, its data checked by
    /// checkMetaImageData() (compressed data are counted here, as they are read).
    MetaImageSliceReader(const std::string& path, MetaImageHeader header);
    MetaImageSliceReader(const MetaImageSliceReader&) = delete;  // bytes_ opens through `this`
    MetaImageSliceReader& operator=(const MetaImageSliceReader&) = delete;

    /// @brief False for what is left to ITK: 64-bit integers, several channels, an intensity
    /// function, two byte-order keys that disagree, compressed data in several files or after
    /// a HeaderSize, fewer than 3 dimensions.
    bool convertible() const;
    /// @brief The first three of DimSize (the slices are dims[0] x dims[1]); when convertible.
    std::array<std::uint64_t, 3> dims() const
    {
        return {header_.dims[0], header_.dims[1], header_.dims[2]};
    }

    void readSlice(float* out) override;

private:
    std::string path_;
    MetaImageHeader header_;
    ChainedBytes bytes_;
    std::vector<unsigned char> raw_;
};

}  // namespace vdbmesh::detail
