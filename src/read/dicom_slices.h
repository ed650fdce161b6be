/// @file dicom_slices.h
/// @brief A DICOM series read one file per slice for streamScan(), with what readDicomSeries()
/// would give: the same series, checks, geometry and values.
#pragma once

#include "read/slice_source.h"

#include "vdbmesh/read/image_io.h"

#include <cstddef>
#include <memory>
#include <string>

namespace vdbmesh::detail {

struct DicomSlices
{
    ImageHeader header;
    std::unique_ptr<SliceSource> slices;
    std::string chosenUid;  ///< as readDicomSeries()'s chosenUid
    bool whole = false;     ///< multi-frame files: `slices` holds the series read whole
};

/// @brief Series `uid` of `dir` (as readDicomSeries() chooses it, not resampled), its slices
/// checked for position and size; memory asked for `heldSlices` slices. A series of
/// multi-frame files is read whole.
/// @throw InputError naming the directory or the file, as readDicomSeries() does.
DicomSlices openDicomSlices(const std::string& dir, const std::string& uid, std::size_t heldSlices);

}  // namespace vdbmesh::detail
