/// @file metaimage_check.h
/// @brief The check of a MetaImage (.mha, .mhd) that ITK's reader does not make: it reads a
/// data file shorter than the header promises, says "data not read completely" on stderr and
/// returns the image with the rest undefined. This reads the header's text and counts the
/// data's bytes (through zlib for CompressedData) before ITK reads it.
#pragma once

#include <string>

namespace vdbmesh::detail {

/// @brief True for .mha and .mhd names.
bool isMetaImagePath(const std::string& path);

/// @brief Throws InputError naming the file (and the .mhd's ElementDataFile) with the bytes its header's DimSize, ElementType and channels need and the
/// bytes found, when fewer are there (after decompression, for CompressedData). Lists of slice
/// files (ElementDataFile LIST or a pattern) and headers ITK would refuse are left to ITK.
void checkMetaImageData(const std::string& path);

}  // namespace vdbmesh::detail
