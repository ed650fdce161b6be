/// @file dicom_series.h
/// @brief DICOM series in a directory, through ITK's GDCM: list them, read one in HU.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <string>
#include <vector>

namespace vdbmesh {

struct DicomSeriesInfo
{
    std::string uid;                 ///< (0020,000E) SeriesInstanceUID
    std::string description;         ///< (0008,103E) SeriesDescription, may be empty
    std::vector<std::string> files;  ///< sorted along the slice normal by GDCM
    int columns = 0, rows = 0;
    std::array<double, 2> pixelSpacing{0, 0};  ///< in-plane, mm
    double sliceSpacing = 0;                   ///< median distance between slice positions, mm
    std::array<double, 9> direction{};         ///< as ITK reads it (row-major)
};

/// @brief The series found in `dir` (not recursive), largest first.
/// @throw InputError naming the directory when it is missing, empty or has no DICOM series.
std::vector<DicomSeriesInfo> listDicomSeries(const std::string& dir);

/// @brief Reads series `uid` (a SeriesInstanceUID or the 1-based number of listDicomSeries'
/// order; empty: the largest) of `dir` in HU (rescale slope and intercept
/// applied by GDCM). Slice positions are checked along the slice normal: a missing slice or
/// uneven spacing is an InputError that names the gap, unless `resample`: then the slices are
/// interpolated linearly onto a uniform grid at the series' median slice spacing.
/// @param chosenUid receives the UID read, if not null.
DenseImage readDicomSeries(
    const std::string& dir, const std::string& uid, bool resample, std::string* chosenUid);

}  // namespace vdbmesh
