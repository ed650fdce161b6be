/// @file stream_scan.h
/// @brief A scan read slice by slice straight into the sparse grid and cleaned up there
/// (prepare_field.h), for the mesher: the dense image is never held, so memory follows the
/// bone, not the scan (a 512x512x1000 float scan is 1 GB dense). NIfTI, MetaImage and NRRD
/// files are read by vdbmesh's own slice readers, a DICOM series one file at a time.
#pragma once

#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/prepare/prepare_field.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/read/scan.h"

#include <string>

namespace vdbmesh {

struct StreamedScan
{
    Scan scan;
    PrepareReport report;
    std::string description;  ///< what readInputImage() would say it read (read_scan.h)
    /// True when the input was read whole after all (only ITK reads its format or voxel type,
    /// or a DICOM series of multi-frame files): the same result, without the memory saved.
    bool readWhole = false;
};

/// @brief True when streamScan() reads `path` slice by slice: a DICOM directory, or a NIfTI
/// (.nii, .nii.gz), MetaImage (.mha, .mhd) or NRRD (.nrrd, .nhdr) file whose voxel type,
/// scaling and layout vdbmesh's readers convert exactly as ITK's reader converts them.
/// (streamScan() takes any other input too, read whole.)
/// @throw InputError naming the file when its header is broken.
bool canStreamScan(const std::string& path);

/// @brief What readInputImage(), prepareField() and denseToScan() give, as far as the mesher can
/// tell: every voxel that is inside (value >= iso) or next to an inside voxel (26 neighbours)
/// has the value prepareField() leaves it; every other voxel reads as the background, the
/// scan's minimum. The mesher reads no other voxel: a cell with an inside corner has all its
/// corners next to it, and a cell without one is empty whatever its values.
/// @param params hysteresis (which needs all values) must be off: its low value NaN.
/// @param progress starts Stage::PREPARE when the reading (with the grid) is done.
/// @throw InputError naming the file, as readImage() does; UsageError for a bad seed;
/// CancelledError.
/// @param read the DICOM series; resampling its slices (which needs them all) must be off.
StreamedScan streamScan(const std::string& path, const PrepareParams& params,
    const Progress& progress = {}, const ReadOptions& read = {});

}  // namespace vdbmesh
