/// @file nifti_slices.h
/// @brief A NIfTI-1 file's voxels, one z-slice at a time, as the floats ITK's reader would
/// give. Why not ITK: ITK 5.2's NiftiImageIO cannot stream (CanStreamRead() is false), so any
/// region read holds the whole image. This reads through zlib, sequentially, .nii and .nii.gz
/// alike, and makes the data checks of nifti_raw_check.h on the way.
#pragma once

#include "read/nifti_raw_check.h"
#include "read/slice_source.h"

#include <zlib.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace vdbmesh::detail {

class NiftiSliceReader : public SliceSource
{
public:
    /// @brief Opens `path` and checks its header as checkNiftiHeader() does.
    /// @throw InputError naming the file.
    explicit NiftiSliceReader(const std::string& path);

    /// @brief False for a voxel type or scaling this does not convert bit for bit as ITK
    /// does (complex, RGB, 64-bit integers; scaled 32-bit integers): read the image whole then.
    bool convertible() const { return convertible_; }
    const std::array<int, 3>& dims() const { return layout_.dims; }

    void readSlice(float* out) override;

private:
    std::string path_;
    std::unique_ptr<gzFile_s, int (*)(gzFile)> file_;
    NiftiLayout layout_;
    bool convertible_ = false;
    bool rescale_ = false;
    double slope_ = 1, inter_ = 0;  ///< as ITK applies them
    int nextSlice_ = 0;
    std::vector<unsigned char> raw_;
};

}  // namespace vdbmesh::detail
