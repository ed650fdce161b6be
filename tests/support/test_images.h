/// @file test_images.h
/// @brief Test helpers: small dense images with a geometry that is not the identity.
#pragma once

#include "vdbmesh/read/dense_image.h"

namespace vdbmesh::test {

/// @brief An image of zeros with anisotropic spacing and an origin far from 0, so that a step
/// that loses the geometry shows it.
inline DenseImage
zeroImage(int nx, int ny, int nz)
{
    DenseImage image;
    image.dims = {nx, ny, nz};
    image.geometry.spacing = {0.5, 0.75, 1.0};
    image.geometry.origin = {-3, 4, -800};
    image.values.assign(image.voxelCount(), 0.0f);
    return image;
}

}  // namespace vdbmesh::test
