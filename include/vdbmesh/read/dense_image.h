/// @file dense_image.h
/// @brief A scan as a plain dense array with its geometry: what image files are read into
/// and phantoms are made as, before the sparse grid.
#pragma once

#include "vdbmesh/read/scan_geometry.h"

#include <array>
#include <cstddef>
#include <vector>

namespace vdbmesh {

/// @brief How an image file stores its voxels: what writeImage() writes and what a phantom's
/// grey values are made to fit.
enum class VoxelType { FLOAT32, INT16, UINT8 };

/// @brief Voxel values, x fastest, then y, then z; index (i,j,k) at world
/// geometry.indexToWorld(i,j,k).
struct DenseImage
{
    std::array<int, 3> dims{0, 0, 0};
    ScanGeometry geometry;
    std::vector<float> values;

    std::size_t voxelCount() const { return std::size_t(dims[0]) * dims[1] * dims[2]; }
    std::size_t index(int i, int j, int k) const
    {
        return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * k);
    }
};

}  // namespace vdbmesh
