/// @file image_filters.h
/// @brief Field preparation on dense scans (ITK): crop, resample, smooth, and morphology of
/// an inside mask. Each keeps the scan's world geometry exact.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <array>
#include <cstdint>
#include <vector>

namespace vdbmesh {

/// @brief The voxels of `image` in the inclusive index box [lo, hi] (clipped to the image).
/// The origin moves so that every kept voxel stays at its world point.
/// @throw UsageError when the box does not overlap the image.
DenseImage cropImage(const DenseImage& image, std::array<int, 3> lo, std::array<int, 3> hi);

/// @brief The inclusive index box covering a world box (LPS mm, any two opposite corners).
void worldBoxToIndexBox(const DenseImage& image, const std::array<double, 3>& a,
    const std::array<double, 3>& b, std::array<int, 3>& lo, std::array<int, 3>& hi);

/// @brief Trilinear resampling onto voxels of `spacing` mm over the same physical extent (the
/// paper sub-sampled its scan to coarser grids); direction and first voxel centre are kept.
DenseImage resampleImage(const DenseImage& image, const std::array<double, 3>& spacing);

/// @brief Gaussian smoothing with standard deviation `sigmaMm` (in mm, so anisotropic voxels
/// are smoothed evenly in space; ITK's recursive Gaussian).
DenseImage smoothImage(const DenseImage& image, double sigmaMm);

/// @brief Binary closing (radius > 0) or opening (radius < 0) of `mask` with a ball of
/// |radius| voxels (ITK's binary morphology).
std::vector<std::uint8_t> closeOrOpenMask(
    const DenseImage& grid, const std::vector<std::uint8_t>& mask, int radius);

}  // namespace vdbmesh
