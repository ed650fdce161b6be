/// @file dicom_pixel_check.h
/// @brief The check of a DICOM file's pixel data that GDCM (inside ITK) does not make: GDCM
/// reads a file cut short inside its pixel data "successfully", with warnings on stderr, and
/// ITK then fails naming no file ("Failed to change to Implicit Transfer Syntax") or meshes
/// what was there. This walks the file's top-level elements (DICOM PS3.5 §7: tags, VRs and
/// lengths, sequences skipped by their lengths or delimiters) to the Pixel Data element and
/// counts its bytes: native data against rows x columns x bits allocated x samples x frames,
/// encapsulated (compressed) data fragment by fragment against the file's end.
#pragma once

#include <string>

namespace vdbmesh::detail {

/// @brief Throws InputError naming the file with the bytes its header promises and the bytes
/// found, when the pixel data are cut short. Files this walk cannot follow (no "DICM" preamble,
/// deflated or big-endian syntaxes, an element it cannot parse) are left to GDCM.
void checkDicomPixelData(const std::string& path);

}  // namespace vdbmesh::detail
