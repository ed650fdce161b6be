/// @file image_io.h
/// @brief Medical image files in and out through ITK: NIfTI (.nii, .nii.gz), MetaImage (.mha,
/// .mhd), NRRD (.nrrd, .nhdr).
#pragma once

#include "vdbmesh/dense_image.h"

#include <string>

namespace vdbmesh {

/// @brief Reads a 3D scalar image, converted to float, with ITK's origin, spacing, direction.
/// @throw std::runtime_error naming the file and the problem (missing, unreadable, not 3D,
/// too large for memory limits).
DenseImage readImage(const std::string& path);

/// @brief Writes `image` (as float) in the format chosen by the file extension; written to a
/// temporary name and renamed when complete.
/// @throw std::runtime_error naming the file and the problem.
void writeImage(const std::string& path, const DenseImage& image);

}  // namespace vdbmesh
