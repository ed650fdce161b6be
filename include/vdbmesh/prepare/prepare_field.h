/// @file prepare_field.h
/// @brief Clean-up of a thresholded scan before meshing, as the paper prepared its L3: keep
/// the bone of interest, drop loose islands (each makes an FE system singular), fill marrow
/// cavities. Works on the field itself, so the mesh still follows the CT values where nothing
/// was removed or filled.
#pragma once

#include "vdbmesh/prepare/prepare_report.h"
#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/vdbmesh.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace vdbmesh {

/// The clean-up's parameters are the pipeline's (vdbmesh.h): it reads iso, hysteresisLow,
/// keepLargest, seeds, minVolumeMm3 (or the island rule) and fillCavities.
using PrepareParams = PipelineParams::Prepare;

/// @brief The clean-up as runs, worked out once from the inside voxels and then applied to a
/// dense image (prepareField) or to a sparse grid read slice by slice (streamScan).
struct PreparePlan
{
    PrepareReport report;
    MaskRuns removed;  ///< inside voxels of the components dropped: they take the background
    MaskRuns filled;   ///< voxels of the cavities filled: they take max(value, iso)
};

/// @brief The fewest voxels a component keeps: those of params.minVolumeMm3 if given, else
/// the island rule's max(islandVoxels, islandFraction of the largest component's voxels).
std::uint64_t islandMinimumVoxels(
    const PrepareParams& params, double voxelVolumeMm3, std::uint64_t largestVoxels);

/// @brief The plan for an image of `inside.dims` with `geometry`, whose voxels >= iso are
/// `inside` (hysteresis, which needs the values, is left to prepareField).
/// @throw UsageError if a seed lies outside the scan or in no inside component.
PreparePlan planPreparation(
    const MaskRuns& inside, const ScanGeometry& geometry, const PrepareParams& params);

/// @brief Analyses the inside region (value >= iso, 18-connected) and its cavities (outside,
/// 6-connected, not reaching the border) and applies the clean-up of `params` to `image`:
/// removed voxels take the scan's minimum, filled voxels max(value, iso).
/// @throw UsageError if a seed lies outside the scan or in no inside component.
PrepareReport prepareField(DenseImage& image, const PrepareParams& params);

}  // namespace vdbmesh
