/// @file nrrd_header.h
/// @brief An NRRD header (.nrrd, .nhdr) read by vdbmesh: the text format teem defines (a magic
/// line, "field: value" lines, a blank line or the end of a detached header), so that the
/// voxel bytes it promises can be counted before ITK allocates them, and so that headers
/// VTK and teem read but ITK refuses (`spacings` beside `space`) can be read at all.
#pragma once

#include "vdbmesh/read/scan_geometry.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh::detail {

struct NrrdHeader
{
    int dimension = 0;
    std::vector<std::uint64_t> sizes;
    std::string type;        ///< the header's type name, for messages
    unsigned typeBytes = 0;  ///< 0: a type vdbmesh does not convert (left to ITK)
    bool isFloat = false, isSigned = false;
    bool bigEndian = false;  ///< of the stored data (irrelevant for one-byte types)
    bool endianGiven = false;
    std::string encoding;  ///< "raw", "gzip", or another teem name (left to ITK)
    /// The data files in order, paths as opened (relative to the header's folder); the
    /// header's own file for attached data.
    std::vector<std::string> dataFiles;
    std::uint64_t attachedOffset = 0;  ///< attached data: the byte after the header's blank line
    long long byteSkip = 0;            ///< per data file; -1: the data are the file's last bytes
    long lineSkip = 0;                 ///< per data file, before the byte skip
    std::string space;                 ///< "" when the header has none
    std::vector<double> spacings;      ///< per axis, when `spacings` is given
    std::vector<std::optional<std::array<double, 3>>> spaceDirections;  ///< none: nullopt
    std::optional<std::array<double, 3>> spaceOrigin;

    std::uint64_t voxels() const;
    std::uint64_t dataBytes() const { return voxels() * typeBytes; }
};

/// @brief True for .nrrd and .nhdr names.
bool isNrrdPath(const std::string& path);

/// @brief The header of `path`; nullopt when it is not one vdbmesh reads (no NRRD magic, a
/// line that is not "field: value", a field it cannot parse), with `problem` saying why. The
/// image reader refuses such a file before ITK sees it: ITK's NRRD reader (teem) leaks its
/// error messages on them. Reads at most 1 MiB of text.
std::optional<NrrdHeader> readNrrdHeader(const std::string& path, std::string* problem = nullptr);

/// @brief Where the voxel bytes of `dataFile` (one of header.dataFiles) begin in the file as
/// stored: after the attached header, teem's line skip and, for raw data, the byte skip (-1:
/// the file's last bytes). Gzip data skip `byteSkip` bytes after inflating.
std::uint64_t nrrdDataStart(
    const std::string& path, const NrrdHeader& header, const std::string& dataFile);

/// @brief Throws InputError naming the file (and the data file) with the bytes the header's
/// sizes and type need and the bytes found, when fewer are there: raw data by file size,
/// gzip data by inflating it (memory bounded) unless `inflateGzip` is false (a reader that
/// counts as it inflates: NrrdSliceReader). Text and hex data are counted too; bzip2 is
/// refused.
void checkNrrdData(const std::string& path, const NrrdHeader& header, bool inflateGzip = true);

/// @brief checkNrrdData()'s message for `dataFile` holding `found` of the bytes it must.
std::string nrrdTruncation(const std::string& path, const NrrdHeader& header,
    const std::string& dataFile, std::uint64_t found);

/// @brief Whether ITK 5.2 refuses this header for its spacing (`spacings` beside `space`)
/// although teem's intent is plain: axis-aligned voxels of those spacings.
bool itkRefusesSpacing(const NrrdHeader& header);

/// @brief The geometry of a header ITK refuses for its spacing, as VTK reads it: the index
/// axes along the world axes, spacings as given, the origin at `space origin` (or 0). `note`
/// receives what was non-standard, for `info` and the records.
/// @throw InputError naming the file: a spacing not positive.
ScanGeometry nrrdGeometry(const std::string& path, const NrrdHeader& header, std::string& note);

}  // namespace vdbmesh::detail
