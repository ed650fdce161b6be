/// @file read_scan.h
/// @brief Any input a lab has, to the mesher's Scan: image files through ITK, a DICOM series
/// directory through GDCM, an OpenVDB .vdb file through openvdb::io.
#pragma once

#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/vdbmesh.h"

#include <string>

namespace vdbmesh {

struct ReadOptions
{
    /// DICOM: the series to read; empty reads the largest.
    std::string seriesUid;
    /// DICOM: interpolate uneven or gapped slices onto a uniform grid at the median spacing
    /// (default: the pipeline's, vdbmesh.h).
    bool resampleSlices = PipelineParams::Read{}.resampleSlices;
};

/// @brief What readInputImage() says it read from an image file: "image file", then what
/// vdbmesh read in ITK's stead, if anything (ImageHeader::geometryNote).
std::string describeImageFile(const std::string& geometryNote);

/// @brief What readInputImage() says it read from a DICOM directory: "DICOM series " and the
/// series' UID (or its number), ", resampled" when its slices were.
std::string describeDicomSeries(const std::string& chosenUid, bool resampled);

/// @brief True for the OpenVDB file extension.
bool isVdbPath(const std::string& path);

/// @brief A dense image from an image file or a DICOM directory (not .vdb).
/// @param description receives a one-line description of what was read (e.g. the series), if
/// not null.
/// @throw InputError naming the file and the cause.
DenseImage readInputImage(
    const std::string& path, const ReadOptions& options, std::string* description = nullptr);

/// @brief The scan at `path`: a .vdb's first float grid with its transform, or readInputImage().
/// @throw InputError naming the file and the cause.
Scan readScan(
    const std::string& path, const ReadOptions& options, std::string* description = nullptr);

/// @brief Writes the scan's grid and transform to a .vdb file (complete or not at all).
/// @throw OutputError naming the file.
void writeVdb(const std::string& path, const Scan& scan);

}  // namespace vdbmesh
