#include "read/nifti_slices.h"

#include "read/stored_value.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

namespace vdbmesh::detail {

namespace {

// The datatypes read here, and whether their values are exact in a float: ITK converts a
// scaled voxel through float or double depending on the type, which agree only when exact.
bool
knownType(int datatype, bool& exactInFloat)
{
    switch (datatype) {
        case 2:
        case 256:
        case 4:
        case 512:
        case 16:
            exactInFloat = true;
            return true;  // u8 i8 i16 u16 f32
        case 8:
        case 768:
        case 64:
            exactInFloat = false;
            return true;  // i32 u32 f64
        default:
            return false;
    }
}

template<typename T>
void
convert(const unsigned char* raw, std::size_t n, bool swapped, bool rescale, double slope,
    double inter, float* out)
{
    for (std::size_t i = 0; i < n; ++i) {
        const T v = storedValue<T>(raw, i * sizeof(T), swapped);
        out[i] = rescale ? float(double(v) * slope + inter) : static_cast<float>(v);
    }
}

}  // namespace

NiftiSliceReader::NiftiSliceReader(const std::string& path)
    : path_(path), file_(gzopen(path.c_str(), "rb"), &gzclose)
{
    if (!file_) throw InputError(path + ": cannot open for reading");
    gzbuffer(file_.get(), 1 << 20);
    const auto layout = readNiftiLayout(path, file_.get());
    if (!layout) return;  // left to ITK, which refuses it
    layout_ = *layout;
    // As ITK's NiftiImageIO: a slope under double's epsilon (0 among them) is taken as 1, the
    // intercept kept; it rescales when the pair is then not (1, 0) (MustRescale). (A slope of
    // 1e-44 with intercept 1 was read unscaled here and +1 by ITK: a fuzz finding.)
    const double eps = std::numeric_limits<double>::epsilon();
    slope_ = std::abs(double(layout_.sclSlope)) < eps ? 1.0 : double(layout_.sclSlope);
    inter_ = layout_.sclInter;
    const double slope = slope_, inter = inter_;
    rescale_ = std::abs(slope - 1.0) > eps || std::abs(inter) > eps;
    bool exact = false;
    convertible_ = knownType(layout_.datatype, exact) && (!rescale_ || exact) &&
        std::isfinite(slope) && std::isfinite(inter) &&
        layout_.voxels ==
            std::uint64_t(layout_.dims[0]) * std::uint64_t(layout_.dims[1]) *
                std::uint64_t(layout_.dims[2]);
    if (!convertible_) return;
    for (std::uint64_t skip = layout_.dataOffset - 348; skip > 0;) {
        unsigned char buffer[4096];
        const unsigned want = unsigned(std::min<std::uint64_t>(sizeof buffer, skip));
        if (gzread(file_.get(), buffer, want) != int(want))
            throw InputError(path + ": ends before its voxel data (truncated)");
        skip -= want;
    }
}

void
NiftiSliceReader::readSlice(float* out)
{
    const std::size_t n = std::size_t(layout_.dims[0]) * std::size_t(layout_.dims[1]);
    const std::size_t bytes = n * layout_.voxelBytes;
    // Floats as they are need no conversion: read straight into `out`.
    const bool asIs = layout_.datatype == 16 && !layout_.swapped && !rescale_;
    if (!asIs) raw_.resize(bytes);
    unsigned char* target = asIs ? reinterpret_cast<unsigned char*>(out) : raw_.data();
    std::size_t got = 0;
    while (got < bytes) {
        const unsigned want = unsigned(std::min<std::size_t>(bytes - got, 1u << 30));
        const int r = gzread(file_.get(), target + got, want);
        if (r <= 0) break;
        got += std::size_t(r);
    }
    if (got < bytes) {
        std::ostringstream m;
        m << path_ << ": truncated: " << std::uint64_t(nextSlice_) * bytes + got << " of "
          << layout_.voxels * layout_.voxelBytes << " bytes of voxel data";
        throw InputError(m.str());
    }
    const bool sw = layout_.swapped;
    const double slope = slope_, inter = inter_;
    switch (asIs ? 0 : layout_.datatype) {
        case 0:
            break;
        case 2:
            convert<std::uint8_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 256:
            convert<std::int8_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 4:
            convert<std::int16_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 512:
            convert<std::uint16_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 8:
            convert<std::int32_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 768:
            convert<std::uint32_t>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 16:
            convert<float>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        case 64:
            convert<double>(raw_.data(), n, sw, rescale_, slope, inter, out);
            break;
        default:
            throw InputError(path_ + ": NIfTI datatype " + std::to_string(layout_.datatype) +
                " cannot be read in slices");
    }
    ++nextSlice_;
}

}  // namespace vdbmesh::detail
