/// @file random_bumps.h
/// @brief Random test volumes for the post-passes that move nodes (warp, relaxation): smooth
/// fields of a few bumps, whose surfaces cross the lattice near its points again and again.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <random>

namespace vdbmesh::test {

/// @brief A 10-21 voxel box holding 2-6 Gaussian bumps plus noise, isovalue 0; with
/// `integerValued` the values are rounded (times 4), so many voxels sit exactly at the
/// isovalue.
DenseImage randomBumpVolume(std::mt19937_64& rng, bool integerValued);

}  // namespace vdbmesh::test
