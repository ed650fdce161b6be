/// @file prepare_field.h
/// @brief Clean-up of a thresholded scan before meshing, as the paper prepared its L3: keep
/// the bone of interest, drop loose islands (each makes an FE system singular), fill marrow
/// cavities. Works on the field itself, so the mesh still follows the CT values where nothing
/// was removed or filled.
#pragma once

#include "vdbmesh/components.h"
#include "vdbmesh/dense_image.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace vdbmesh {

struct PrepareParams
{
    double iso = 200.0;
    /// Hysteresis thresholding (Canny 1986): voxels >= this lower value that are connected
    /// (18-connected) to a voxel >= iso become inside too; NaN (default) turns it off. This is
    /// the region-growing step of Kang, Engelke and Kalender's 3D adaptive segmentation of bone
    /// in CT (IEEE TMI 22(5), 2003): it keeps thin cortex and trabeculae that dip below the
    /// global threshold but continue bone that clearly exceeds it.
    double hysteresisLow = std::numeric_limits<double>::quiet_NaN();
    /// Keep only the largest inside component.
    bool keepLargest = false;
    /// Keep only the components containing these world points (mm, LPS); empty: all.
    std::vector<std::array<double, 3>> seeds;
    /// Drop inside components smaller than this (mm^3); 0 keeps all.
    double minVolumeMm3 = 0.0;
    /// Fill outside components that do not reach the scan border (cavities).
    bool fillCavities = false;
};

/// @brief What the scan held and what was changed (voxel counts and mm^3).
struct PrepareReport
{
    struct Part
    {
        std::uint64_t voxels = 0;
        double volumeMm3 = 0;
        std::array<double, 3> worldPoint{};   ///< the part's first voxel, world mm
    };
    std::vector<Part> components;         ///< inside components before clean-up, largest first
    std::vector<Part> cavities;           ///< enclosed outside components
    std::uint64_t removedComponents = 0, removedVoxels = 0;
    std::uint64_t filledCavities = 0, filledVoxels = 0;
    std::uint64_t grownVoxels = 0;   ///< voxels added by hysteresis
};

/// @brief The clean-up as runs, worked out once from the inside voxels and then applied to a
/// dense image (prepareField) or to a sparse grid read slice by slice (streamScan).
struct PreparePlan
{
    PrepareReport report;
    MaskRuns removed;   ///< inside voxels of the components dropped: they take the background
    MaskRuns filled;    ///< voxels of the cavities filled: they take max(value, iso)
};

/// @brief The plan for an image of `inside.dims` with `geometry`, whose voxels >= iso are
/// `inside` (hysteresis, which needs the values, is left to prepareField).
/// @throw UsageError if a seed lies outside the scan or in no inside component.
PreparePlan planPreparation(const MaskRuns& inside, const ScanGeometry& geometry, const PrepareParams& params);

/// @brief Analyses the inside region (value >= iso, 18-connected) and its cavities (outside,
/// 6-connected, not reaching the border) and applies the clean-up of `params` to `image`:
/// removed voxels take the scan's minimum, filled voxels max(value, iso).
/// @throw UsageError if a seed lies outside the scan or in no inside component.
PrepareReport prepareField(DenseImage& image, const PrepareParams& params);

}  // namespace vdbmesh
