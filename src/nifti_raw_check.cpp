#include "nifti_raw_check.h"

#include "vdbmesh/errors.h"

#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

namespace vdbmesh::detail {

namespace {

bool
endsWith(const std::string& s, const char* suffix)
{
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

template<typename T>
T
field(const unsigned char* header, std::size_t offset)
{
    T v;
    std::memcpy(&v, header + offset, sizeof v);
    return v;
}

}  // namespace

bool
isNiftiPath(const std::string& path)
{
    return endsWith(path, ".nii") || endsWith(path, ".nii.gz");
}

void
checkNiftiRaw(const std::string& path)
{
    std::unique_ptr<gzFile_s, decltype(&gzclose)> f(gzopen(path.c_str(), "rb"), &gzclose);
    if (!f) throw InputError(path + ": cannot open for reading");
    unsigned char header[348];
    if (gzread(f.get(), header, sizeof header) != int(sizeof header)) {
        throw InputError(path + ": too short for a NIfTI header");
    }
    // Only little-endian NIfTI-1 is checked here; anything else is left to ITK.
    if (field<std::int32_t>(header, 0) != 348) return;
    const auto* dim = reinterpret_cast<const unsigned char*>(header + 40);
    const int ndim = field<std::int16_t>(dim, 0);
    std::size_t voxels = 1;
    for (int d = 1; d <= std::min(ndim, 7); ++d) voxels *= std::size_t(std::max<std::int16_t>(field<std::int16_t>(dim, 2 * d), 0));
    const int datatype = field<std::int16_t>(header, 70);
    const int bitpix = field<std::int16_t>(header, 72);
    for (int a = 1; a <= 3 && a <= ndim; ++a) {
        const float s = field<float>(header, 76 + 4 * a);
        if (!(s > 0) || !std::isfinite(s)) {
            std::ostringstream m;
            m << path << ": voxel spacing (pixdim[" << a << "]) is " << s << "; it must be positive";
            throw InputError(m.str());
        }
    }
    const float voxOffset = field<float>(header, 108);
    if (ndim < 1 || ndim > 7 || bitpix <= 0 || voxOffset < 348) return;   // ITK will say
    // Skip to the data, then stream it: count the bytes and, for float data, look for NaN/Inf.
    std::vector<char> skip(std::size_t(voxOffset) - 348);
    if (!skip.empty() && gzread(f.get(), skip.data(), unsigned(skip.size())) != int(skip.size())) {
        throw InputError(path + ": ends before its voxel data (truncated)");
    }
    const std::size_t expected = voxels * std::size_t(bitpix / 8);
    const bool isFloat32 = datatype == 16, isFloat64 = datatype == 64;
    std::vector<char> buffer(1 << 20);
    std::size_t got = 0, nonFinite = 0;
    while (got < expected) {
        const unsigned want = unsigned(std::min(buffer.size(), expected - got));
        const int n = gzread(f.get(), buffer.data(), want);
        if (n <= 0) break;
        if (isFloat32) {
            for (int i = 0; i + 4 <= n; i += 4) nonFinite += !std::isfinite(field<float>(reinterpret_cast<unsigned char*>(buffer.data()), std::size_t(i)));
        } else if (isFloat64) {
            for (int i = 0; i + 8 <= n; i += 8) nonFinite += !std::isfinite(field<double>(reinterpret_cast<unsigned char*>(buffer.data()), std::size_t(i)));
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

}  // namespace vdbmesh::detail
