#include "read/nifti_raw_check.h"

#include "read/stored_value.h"

#include "util/path_suffix.h"
#include "vdbmesh/util/errors.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

namespace vdbmesh::detail {

namespace {

// Physical bounds of a scan's geometry, in mm: 1 nm to 1 km voxels, positions within 1000 km.
constexpr float kMinSpacingMm = 1e-6f, kMaxSpacingMm = 1e6f, kMaxCoordinateMm = 1e9f;

// Bytes per voxel of a NIfTI-1 datatype code; 0 for codes not in the standard.
unsigned
niftiVoxelBytes(int datatype)
{
    switch (datatype) {
        case 2:
        case 256:
            return 1;  // uint8, int8
        case 4:
        case 512:
            return 2;  // int16, uint16
        case 8:
        case 16:
        case 768:
        case 2304:
            return 4;  // int32, float32, uint32, RGBA32
        case 128:
            return 3;  // RGB24
        case 32:
        case 64:
        case 1024:
        case 1280:
            return 8;  // complex64, float64, int64, uint64
        case 1536:
        case 1792:
            return 16;  // float128, complex128
        case 2048:
            return 32;  // complex256
        default:
            return 0;
    }
}

}  // namespace

bool
isNiftiPath(const std::string& path)
{
    return endsWith(path, ".nii") || endsWith(path, ".nii.gz");
}

std::optional<NiftiLayout>
readNiftiLayout(const std::string& path, gzFile f)
{
    unsigned char header[348];
    if (gzread(f, header, sizeof header) != int(sizeof header)) {
        throw InputError(path + ": too short for a NIfTI header");
    }
    // niftilib reads a header without NIfTI-1's magic as ANALYZE 7.5: voxels from offset 0
    // (the header's own bytes), unscaled, no orientation. The checks here and the slice reader
    // read NIfTI-1 only, so such a file read otherwise by each (a fuzz finding: streamed and
    // whole reads differed); nibabel refuses it too.
    if (std::memcmp(header + 344, "n+1\0", 4) != 0) {
        const auto size = storedValue<std::int32_t>(header, 0);
        if (size == 540 || storedValue<std::int32_t>(header, 0, true) == 540)
            throw InputError(
                path + ": is a NIfTI-2 file, which ITK 5.2 cannot read; save it as NIfTI-1");
        throw InputError(path +
            ": is not a NIfTI-1 file: its header lacks the magic 'n+1' at byte 344 (an ANALYZE "
            "7.5 header, or a damaged one)");
    }
    // NIfTI-1 in either byte order, told apart as niftilib (inside ITK) does: by dim[0], not
    // by sizeof_hdr, which niftilib does not insist on (a fuzz finding: a header with a bad
    // sizeof_hdr skipped these checks and ITK aborted on its sform). A dim[0] bad both ways is
    // refused by ITK itself.
    auto validRank = [](std::int16_t d) { return d >= 1 && d <= 7; };
    const bool swapped = !validRank(storedValue<std::int16_t>(header, 40));
    if (swapped && !validRank(storedValue<std::int16_t>(header, 40, true))) return std::nullopt;
    auto get16 = [&](std::size_t at) { return storedValue<std::int16_t>(header, at, swapped); };
    auto getFloat = [&](std::size_t at) { return storedValue<float>(header, at, swapped); };
    const int ndim = get16(40);
    // At most 7 factors below 2^15: the product fits in 64 bits (the data size may not).
    // niftilib reads a dimension <= 0 as 1, so this does too (a fuzz finding: counted as 0,
    // the data check passed and ITK allocated 20483 x 1 x 11375 floats for a 369-byte file).
    std::uint64_t voxels = 1;
    for (int d = 1; d <= std::min(ndim, 7); ++d)
        voxels *= std::uint64_t(std::max<std::int16_t>(get16(40 + 2 * d), 1));
    const int datatype = get16(70);
    const int bitpix = get16(72);
    // Spacing and orientation within physical bounds: ITK's reader aborts the whole process
    // (vnl's assert_finite in an SVD) when the matrix it derives from them is not finite,
    // which finite but extreme header values also cause (fuzz finding).
    for (int a = 1; a <= 3 && a <= ndim; ++a) {
        const float s = getFloat(76 + 4 * a);
        if (!(s >= kMinSpacingMm && s <= kMaxSpacingMm)) {
            std::ostringstream m;
            m << path << ": voxel spacing (pixdim[" << a << "]) is " << s
              << "; it must be positive, " << kMinSpacingMm << " to " << kMaxSpacingMm << " mm";
            throw InputError(m.str());
        }
    }
    auto bounded = [](float v) { return std::abs(v) <= kMaxCoordinateMm; };  // false for NaN
    for (std::size_t at : {76u, 256u, 260u, 264u, 268u, 272u, 276u}) {
        if (!bounded(getFloat(at)))
            throw InputError(path + ": the orientation (qform) has NaN, infinite or absurd values");
    }
    for (std::size_t at = 280; at < 328; at += 4) {
        if (!bounded(getFloat(at)))
            throw InputError(path + ": the orientation (sform) has NaN, infinite or absurd values");
    }
    if (get16(254) > 0) {  // sform_code: the sform is used; its columns are the voxel axes
        for (int c = 0; c < 3; ++c) {
            double norm2 = 0;
            for (int r = 0; r < 3; ++r)
                norm2 += std::pow(double(getFloat(280 + 16 * r + 4 * c)), 2);
            if (!(std::sqrt(norm2) >= kMinSpacingMm))
                throw InputError(path + ": the sform maps a voxel axis to (almost) nothing");
        }
    }
    const float voxOffset = getFloat(108);
    if (ndim < 1 || ndim > 7) return std::nullopt;  // ITK refuses the header
    // niftilib converts vox_offset to an int: beyond +-2^31 that is undefined (here too).
    if (voxels > std::numeric_limits<std::uint64_t>::max() / 16 ||
        !(voxOffset < 0x1p31f && voxOffset > -0x1p31f)) {
        throw InputError(path + ": the header's dimensions or data offset are impossibly large");
    }
    // ITK sizes its buffer by the datatype (bitpix only when the datatype is unknown to us):
    // the data must be in the file before that buffer is allocated.
    const unsigned voxelBytes =
        niftiVoxelBytes(datatype) ? niftiVoxelBytes(datatype) : unsigned(std::max(bitpix, 0) / 8);
    if (voxelBytes == 0) {
        throw InputError(path + ": NIfTI datatype " + std::to_string(datatype) + " (bitpix " +
            std::to_string(bitpix) + ") has no voxel size");
    }
    NiftiLayout layout;
    layout.swapped = swapped;
    for (int a = 0; a < 3; ++a)
        layout.dims[a] = a < ndim ? std::max<std::int16_t>(get16(42 + 2 * a), 1) : 1;
    layout.voxels = voxels;
    layout.datatype = datatype;
    layout.voxelBytes = voxelBytes;
    // Where niftilib (inside ITK) reads the data of a single file: vox_offset truncated to an
    // int, and at least the header's 348 bytes. (The standard says at least 352; taking 352
    // here read 4 bytes later than ITK when vox_offset is below: a fuzz finding, the streamed
    // read differed from the whole one.)
    layout.dataOffset = std::uint64_t(std::max<std::int64_t>(std::int64_t(voxOffset), 348));
    layout.sclSlope = getFloat(112);
    layout.sclInter = getFloat(116);
    layout.rank = ndim;
    for (int a = 0; a < 3; ++a) layout.pixdim[a] = getFloat(80 + 4 * std::size_t(a));
    layout.sformCode = get16(254);
    for (std::size_t i = 0; i < layout.srow.size(); ++i) layout.srow[i] = getFloat(280 + 4 * i);
    return layout;
}

namespace {

void
checkNifti(const std::string& path, bool withData)
{
    std::unique_ptr<gzFile_s, decltype(&gzclose)> f(gzopen(path.c_str(), "rb"), &gzclose);
    if (!f) throw InputError(path + ": cannot open for reading");
    const auto layout = readNiftiLayout(path, f.get());
    if (!layout || !withData) return;
    const bool swapped = layout->swapped;
    const int datatype = layout->datatype;
    const std::uint64_t voxels = layout->voxels;
    const unsigned voxelBytes = layout->voxelBytes;
    // Skip to the data, then stream it: count the bytes and, for float data, look for NaN/Inf.
    // Both go through one bounded buffer, whatever the header claims.
    std::vector<char> buffer(1 << 20);
    for (std::uint64_t skip = layout->dataOffset - 348; skip > 0;) {
        const unsigned want = unsigned(std::min<std::uint64_t>(buffer.size(), skip));
        if (gzread(f.get(), buffer.data(), want) != int(want)) {
            throw InputError(path + ": ends before its voxel data (truncated)");
        }
        skip -= want;
    }
    const std::uint64_t expected = voxels * voxelBytes;
    const bool isFloat32 = datatype == 16, isFloat64 = datatype == 64;
    std::uint64_t got = 0, nonFinite = 0;
    while (got < expected) {
        const unsigned want = unsigned(std::min<std::uint64_t>(buffer.size(), expected - got));
        const int n = gzread(f.get(), buffer.data(), want);
        if (n <= 0) break;
        const auto* bytes = reinterpret_cast<const unsigned char*>(buffer.data());
        if (isFloat32) {
            for (int i = 0; i + 4 <= n; i += 4)
                nonFinite += !std::isfinite(storedValue<float>(bytes, std::size_t(i), swapped));
        } else if (isFloat64) {
            for (int i = 0; i + 8 <= n; i += 8)
                nonFinite += !std::isfinite(storedValue<double>(bytes, std::size_t(i), swapped));
        }
        got += std::size_t(n);
    }
    if (got < expected) {
        std::ostringstream m;
        m << path << ": truncated: " << got << " of " << expected << " bytes of voxel data";
        throw InputError(m.str());
    }
    if (nonFinite) {
        std::ostringstream m;
        m << path << ": " << nonFinite << " voxel value(s) are NaN or infinite";
        throw InputError(m.str());
    }
}

}  // namespace

void
checkNiftiHeader(const std::string& path)
{
    checkNifti(path, false);
}

void
checkNiftiRaw(const std::string& path)
{
    checkNifti(path, true);
}

}  // namespace vdbmesh::detail
