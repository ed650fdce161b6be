/// @file metaimage_header.h
/// @brief A MetaImage header (.mha, .mhd) read by vdbmesh: its text, its element type and
/// byte order, and where its data are (attached, one file, a LIST or a pattern of slice
/// files). For the check ITK's reader does not make (it reads a data file shorter than the
/// header promises, says "data not read completely" on stderr and returns the image with the
/// rest undefined) and for reading the data slice by slice (metaimage_slices.h).
#pragma once

#include "read/stored_value.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vdbmesh::detail {

struct MetaImageHeader
{
    std::map<std::string, std::string> fields;  ///< every "Key = Value" line, trimmed
    std::string elementType;                    ///< MET_SHORT, ...
    StoredType stored;                          ///< bytes 0: a type MetaIO lacks (refused)
    bool bigEndian = false;                     ///< of the stored data (the machine's if unsaid)
    std::string dimText;                        ///< DimSize, for messages
    std::vector<std::uint64_t> dims;
    long channels = 1;
    bool local = false;       ///< ElementDataFile LOCAL: the data follow the header
    bool compressed = false;  ///< CompressedData True: a zlib stream
    /// The data files in order (the header's own file when LOCAL), split evenly.
    std::vector<std::string> files;
    std::uint64_t localOffset = 0;  ///< LOCAL: the byte after the ElementDataFile line
    long headerSize = 0;            ///< bytes to skip in each data file; -1: the data end it
    std::uint64_t dataBytes = 0;    ///< of all files together

    /// @brief The value of `key`, "" when the header has none.
    std::string field(const char* key) const;
    std::uint64_t bytesPerFile() const { return dataBytes / files.size(); }
    /// @brief Where the (stored or compressed) data of `file`, one of `files`, begin.
    std::uint64_t dataStart(const std::string& file) const;
};

/// @brief A MetaIO boolean: true when the value starts with T, t or 1.
bool metaIoTrue(const std::string& value);

/// @brief True for .mha and .mhd names.
bool isMetaImagePath(const std::string& path);

/// @brief The header of `path`. Throws InputError naming the file for what MetaIO would
/// misread or abort on (fuzz findings): a line that is not "Key = Value" with a plain key, a
/// key given twice, more than 200 keys, no NDims, DimSize, ElementType or ElementDataFile, a
/// type MetaIO lacks, DimSize not whole positive numbers or over 2^50 bytes, a pattern or
/// LIST of data files vdbmesh cannot expand, data that cannot be split evenly among them.
MetaImageHeader readMetaImageHeader(const std::string& path);

/// @brief Throws InputError naming the file (and the .mhd's data file): a data file that
/// cannot be read, or data shorter than the header's DimSize, ElementType and channels need
/// (after inflating, for CompressedData, unless `inflate` is false: a reader that counts as
/// it inflates, MetaImageSliceReader), with the bytes needed and found; for lists of slice
/// files every file. Runs before ITK reads the header.
void checkMetaImageData(
    const std::string& path, const MetaImageHeader& header, bool inflate = true);

/// @brief checkMetaImageData()'s message for `file` holding `found` of the bytes it must.
std::string metaImageTruncation(const std::string& path, const MetaImageHeader& header,
    const std::string& file, std::uint64_t found);

}  // namespace vdbmesh::detail
