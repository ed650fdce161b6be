/// @file nifti_raw_check.h
/// @brief Checks of a NIfTI-1 file that ITK's reader does not make: niftilib silently turns
/// NaN/Inf voxels into 0, reads short files without complaint and substitutes 1 for a zero
/// pixdim. This reads the raw header and data (through zlib, so .nii and .nii.gz alike).
#pragma once

#include <string>

namespace vdbmesh::detail {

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
