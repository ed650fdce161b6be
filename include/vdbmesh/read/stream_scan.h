/// @file stream_scan.h
/// @brief A NIfTI scan read slice by slice straight into the sparse grid and cleaned up there
/// (prepare_field.h), for the mesher: the dense image is never held, so memory follows the
/// bone, not the scan (a 512x512x1000 float scan is 1 GB dense).
#pragma once

#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/read/scan.h"

#include <string>

namespace vdbmesh {

struct StreamedScan
{
    Scan scan;
    PrepareReport report;
    std::string geometryNote;  ///< as ImageHeader::geometryNote (image_io.h)
};

/// @brief True when streamScan() can read `path`: a NIfTI file (.nii, .nii.gz) whose voxel
/// type and scaling convert exactly as ITK's reader converts them.
/// @throw InputError naming the file when its header is broken.
bool canStreamScan(const std::string& path);

/// @brief What readImage(), prepareField() and denseToScan() give, as far as the mesher can
/// tell: every voxel that is inside (value >= iso) or next to an inside voxel (26 neighbours)
/// has the value prepareField() leaves it; every other voxel reads as the background, the
/// scan's minimum. The mesher reads no other voxel: a cell with an inside corner has all its
/// corners next to it, and a cell without one is empty whatever its values.
/// @param params hysteresis (which needs all values) must be off: its low value NaN.
/// @param progress starts Stage::PREPARE when the reading (with the grid) is done.
/// @throw InputError naming the file, as readImage() does; UsageError for a bad seed;
/// CancelledError.
StreamedScan streamScan(
    const std::string& path, const PrepareParams& params, const Progress& progress = {});

}  // namespace vdbmesh
