/// @file trabecular_phantom.h
/// @brief The trabecular phantom's voxels (phantom.h), apart from the analytic shapes.
#pragma once

#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/read/phantom.h"

namespace vdbmesh::detail {

/// @brief Fills `image.values` for an image whose dims and geometry are set: rods and plates
/// of a Voronoi diagram, thresholded at the quantile that makes params.boneFraction of the
/// voxels bone, with partial-volume ramps and clamped noise.
/// @throw std::invalid_argument when the parameters are out of range or the bone is not one
/// face-connected piece reaching all six sides of the volume.
void fillTrabecularPhantom(const PhantomParams& params, DenseImage& image);

}  // namespace vdbmesh::detail
