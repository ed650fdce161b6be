/// @file image_stats.h
/// @brief What `vdbmesh info` tells about a scan: orientation codes, value range, histogram
/// and a suggested bone isovalue.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <string>
#include <vector>

namespace vdbmesh {

/// @brief The anatomical direction each index axis points to, e.g. "P-I-R" (nibabel's axis
/// codes): L/R, P/A, S/I from the dominant component of each direction column in LPS world.
std::string axisCodes(const ScanGeometry& geometry);

struct ImageStats
{
    float minimum = 0, maximum = 0;
    double mean = 0;
    /// Equal-width bins over [minimum, maximum].
    std::vector<std::size_t> histogram;
    /// Otsu's threshold (Otsu 1979) over the voxels above -200 (soft tissue and bone, not
    /// air), a starting point for --iso on CT in HU.
    double suggestedBoneIso = 0;
};

ImageStats computeImageStats(const DenseImage& image, int bins = 12);

}  // namespace vdbmesh
