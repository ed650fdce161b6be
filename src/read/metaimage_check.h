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

/// @brief Throws InputError naming the file (and the .mhd's ElementDataFile): a header without
/// NDims, DimSize, ElementType or ElementDataFile, a data file that cannot be read, or data
/// shorter than the header's DimSize, ElementType and channels need (after decompression, for
/// CompressedData), with the bytes needed and found; for lists of slice files (ElementDataFile
/// LIST or a pattern) every file. Runs before ITK reads the header.
void checkMetaImageData(const std::string& path);

}  // namespace vdbmesh::detail
