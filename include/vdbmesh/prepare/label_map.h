/// @file label_map.h
/// @brief Label maps: resampled onto the scan by physical point, their chosen labels meshed
/// as one body through a smooth signed distance, each element given the label at its centroid.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/read/dense_image.h"

#include <cstdint>
#include <vector>

namespace vdbmesh {

/// @brief The label at every voxel of `grid`: the label image's voxel nearest to the voxel's
/// world point (0 outside the label image). Labels are rounded to integers.
std::vector<std::int32_t> labelsOnGrid(const DenseImage& labels, const DenseImage& grid);

/// @brief A smooth signed distance (mm, positive inside) of `mask` on `grid`'s voxels,
/// honouring anisotropic spacing (ITK's SignedMaurerDistanceMap of the mask and of its
/// complement, averaged, so the zero level lies halfway between inside and outside voxels).
DenseImage signedDistanceOfMask(const DenseImage& grid, const std::vector<std::uint8_t>& mask);

/// @brief Per element (hexes, then tets, then pyramids, as written), the label of the voxel
/// nearest to its centroid; where that voxel's label is not one of `chosen` (the centroid of
/// a boundary element can fall just outside), the chosen label nearest to the centroid within
/// two voxels. Stored in mesh.elementLabel.
void assignElementLabels(VolumeMesh& mesh, const DenseImage& grid,
    const std::vector<std::int32_t>& labels, const std::vector<std::int32_t>& chosen);

}  // namespace vdbmesh
