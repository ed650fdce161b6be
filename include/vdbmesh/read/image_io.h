/// @file image_io.h
/// @brief Medical image files in and out through ITK: NIfTI (.nii, .nii.gz), MetaImage (.mha,
/// .mhd), NRRD (.nrrd, .nhdr).
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <array>
#include <string>

namespace vdbmesh {

/// @brief Reads a 3D scalar image (any integer or float voxel type), converted to float, with
/// ITK's origin, spacing and direction. The header is checked before any voxel is allocated.
/// @throw InputError naming the file and the problem: missing, unknown format, unreadable or
/// truncated, 2D or 4D, vector voxels, spacing not positive, more voxels than memory can hold,
/// NaN or infinite values.
/// @param geometryNote receives ImageHeader::geometryNote, if not null.
DenseImage readImage(const std::string& path, std::string* geometryNote = nullptr);

/// @brief The size and geometry of an image file, exactly as readImage() would give them,
/// after the same header checks; no voxel is read. The memory check asks for the whole image,
/// or with `heldSlices` > 0 for that many slices (a reader that holds a few slices at a time).
struct ImageHeader
{
    std::array<int, 3> dims{0, 0, 0};
    ScanGeometry geometry;
    /// Empty when the geometry is ITK's; else what vdbmesh read instead, for `info` and the
    /// records (a NIfTI sform ITK 5.2 refuses: read/nifti_sform.h).
    std::string geometryNote;
};
ImageHeader readImageHeader(const std::string& path, std::size_t heldSlices = 0);

/// @brief Turns off ITK's warnings on stderr (e.g. on slice spacing, which vdbmesh checks
/// itself and reports as one-line errors).
void silenceReaderWarnings();

/// @brief Throws InputError naming `what` if any value of `image` is NaN or infinite.
void checkFiniteValues(const std::string& what, const DenseImage& image);

/// @brief Writes `image` in the format chosen by the file extension (.nii, .nii.gz, .nrrd,
/// .nhdr, .mha, .mhd), its voxels stored as `type` (integers rounded to the nearest); the files
/// appear only when complete. `compress` chooses for MetaImage (zlib) and NRRD (gzip); NIfTI is
/// compressed by its name (.nii.gz).
/// @throw OutputError naming the file and the problem, among them a value `type` cannot hold.
void writeImage(const std::string& path, const DenseImage& image, bool compress = true,
    VoxelType type = VoxelType::FLOAT32);

/// @brief "float", "int16" or "uint8"; parseVoxelType() is its inverse.
std::string voxelTypeName(VoxelType type);
/// @throw std::invalid_argument for another name.
VoxelType parseVoxelType(const std::string& name);

/// @brief Whether writeImage()'s `compress` chooses for this name: MetaImage and NRRD.
bool compressionIsChosen(const std::string& path);

}  // namespace vdbmesh
