/// @file nifti_raw_check.h
/// @brief Checks of a NIfTI-1 file that ITK's reader does not make: niftilib silently turns
/// NaN/Inf voxels into 0, reads short files without complaint and substitutes 1 for a zero
/// pixdim. This reads the raw header and data (through zlib, so .nii and .nii.gz alike).
#pragma once

#include <zlib.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace vdbmesh::detail {

/// @brief Where a NIfTI-1 file's voxels are and how they are stored.
struct NiftiLayout
{
    bool swapped = false;              ///< written on a machine of the other byte order
    std::array<int, 3> dims{1, 1, 1};  ///< dim[1..3], a dimension <= 0 read as 1 (niftilib)
    std::uint64_t voxels = 0;          ///< all dimensions, as niftilib counts them
    int datatype = 0;
    unsigned voxelBytes = 0;
    std::uint64_t dataOffset = 352;        ///< of the first voxel, from the start of the file
    float sclSlope = 0, sclInter = 0;      ///< value = slope * stored + inter, unless slope is 0
    int rank = 3;                          ///< dim[0]
    std::array<float, 3> pixdim{1, 1, 1};  ///< pixdim[1..3], the spacing the header states
    int sformCode = 0;                     ///< 0: no sform
    std::array<float, 12> srow{};          ///< srow_x, srow_y, srow_z: RAS mm of a voxel index
};

/// @brief Reads and checks the 348-byte header from `f` (positioned at the start) as
/// checkNiftiHeader() does; nullopt for a header only ITK can judge (it refuses it).
std::optional<NiftiLayout> readNiftiLayout(const std::string& path, gzFile f);

/// @brief True for .nii and .nii.gz names.
bool isNiftiPath(const std::string& path);

/// @brief The header checks of checkNiftiRaw only, for before ITK reads the header: ITK's
/// reader aborts the process on a non-finite orientation.
void checkNiftiHeader(const std::string& path);

/// @brief Throws InputError naming the file for: spacing (pixdim 1-3) not positive or not
/// finite, a non-finite orientation (qform/sform), impossibly large dimensions or data offset,
/// data shorter than the header promises, NaN or infinite float voxels. Streams the data;
/// memory stays bounded. Either byte order; other headers are left to ITK.
void checkNiftiRaw(const std::string& path);

}  // namespace vdbmesh::detail
