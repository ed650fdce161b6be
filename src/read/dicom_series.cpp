// DICOM through ITK's GDCM bindings. GDCMSeriesFileNames groups files by series UID and sorts
// them along the slice normal; GDCMImageIO decodes every transfer syntax GDCM knows (the
// shared sample is JPEG 2000 lossless) and applies RescaleSlope/Intercept, so float output is
// HU. Slice geometry is checked here because ITK's series reader silently assumes even spacing.
#include "vdbmesh/read/dicom_series.h"

#include "read/dicom_pixel_check.h"
#include "read/dicom_slices.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/memory_guard.h"

#include "read/itk_image.h"

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageSeriesReader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace vdbmesh {

namespace {

using FloatImage = itk::Image<float, 3>;

std::string
firstLine(const itk::ExceptionObject& e)
{
    std::string d = e.GetDescription();
    const auto nl = d.find('\n');
    return nl == std::string::npos ? d : d.substr(0, nl);
}

std::string
trimmed(std::string s)
{
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    return s;
}

// Header of one file: position, orientation, size, spacing (no pixel data).
struct SliceHeader
{
    std::array<double, 3> position{}, rowDir{}, colDir{};
    int columns = 0, rows = 0;
    std::array<double, 2> spacing{};
    std::string description;
    std::string seriesUid;
    unsigned frames = 1;
};

SliceHeader
readSliceHeader(const std::string& file)
{
    auto io = itk::GDCMImageIO::New();
    io->SetFileName(file);
    try {
        io->ReadImageInformation();
    } catch (const itk::ExceptionObject& e) {
        throw InputError(file + ": not a readable DICOM image (" + firstLine(e) + ")");
    }
    SliceHeader h;
    for (int a = 0; a < 3; ++a) {
        h.position[a] = io->GetOrigin(a);
        h.rowDir[a] = io->GetDirection(0)[a];
        h.colDir[a] = io->GetDirection(1)[a];
    }
    h.columns = int(io->GetDimensions(0));
    h.rows = int(io->GetDimensions(1));
    h.spacing = {io->GetSpacing(0), io->GetSpacing(1)};
    if (io->GetNumberOfDimensions() > 2) h.frames = unsigned(io->GetDimensions(2));
    std::string d;
    if (io->GetValueFromTag("0008|103e", d)) h.description = trimmed(d);
    if (io->GetValueFromTag("0020|000e", d)) h.seriesUid = trimmed(d);
    return h;
}

// Positions of the slices along the normal (in `z`), and the check that they are evenly
// spaced (skipped when `allowUneven`). Returns the median slice distance.
double
checkSliceSpacing(const std::string& dir, const std::vector<std::string>& files,
    std::vector<SliceHeader>& headers, std::vector<double>& z, bool allowUneven = false)
{
    headers.clear();
    z.clear();
    for (const auto& f : files) headers.push_back(readSliceHeader(f));
    if (headers.size() < 2) return 1.0;  // a single slice: thickness unknown, 1 mm
    const auto& r = headers[0].rowDir;
    const auto& c = headers[0].colDir;
    const std::array<double, 3> n{
        r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
    for (const auto& h : headers)
        z.push_back(n[0] * h.position[0] + n[1] * h.position[1] + n[2] * h.position[2]);
    std::vector<double> gaps;
    for (std::size_t i = 1; i < z.size(); ++i) gaps.push_back(std::abs(z[i] - z[i - 1]));
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    if (median < 1e-6)
        throw InputError(dir + ": slices share the same position; not one 3D series");
    for (std::size_t i = 0; i < gaps.size() && !allowUneven; ++i) {
        if (std::abs(gaps[i] - median) <= 0.01 * median + 1e-3) continue;
        std::ostringstream s;
        const double missing = gaps[i] / median - 1.0;
        if (std::abs(missing - std::round(missing)) < 0.05 && std::round(missing) >= 1) {
            s << dir << ": " << std::round(missing) << " slice(s) missing between "
              << std::filesystem::path(files[i]).filename().string() << " (at " << z[i]
              << " mm) and " << std::filesystem::path(files[i + 1]).filename().string() << " (at "
              << z[i + 1] << " mm): gap " << gaps[i] << " mm, slice spacing " << median << " mm";
        } else {
            s << dir << ": uneven slice spacing: " << gaps[i] << " mm between "
              << std::filesystem::path(files[i]).filename().string() << " and "
              << std::filesystem::path(files[i + 1]).filename().string() << ", elsewhere " << median
              << " mm";
        }
        throw InputError(s.str());
    }
    return median;
}

}  // namespace

std::vector<DicomSeriesInfo>
listDicomSeries(const std::string& dir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such directory");
    if (fs::is_empty(dir, ec)) throw InputError(dir + ": the directory is empty");
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(false);
    names->SetDirectory(dir);
    std::vector<DicomSeriesInfo> out;
    for (const auto& key : names->GetSeriesUIDs()) {
        DicomSeriesInfo s;
        s.files = names->GetFileNames(key);
        if (s.files.empty()) continue;
        const SliceHeader h = readSliceHeader(s.files.front());
        s.uid = h.seriesUid;
        s.description = h.description;
        s.columns = h.columns;
        s.rows = h.rows;
        s.pixelSpacing = h.spacing;
        for (int a = 0; a < 3; ++a) {
            s.direction[3 * a + 0] = h.rowDir[a];
            s.direction[3 * a + 1] = h.colDir[a];
        }
        const auto& r = h.rowDir;
        const auto& c = h.colDir;
        s.direction[2] = r[1] * c[2] - r[2] * c[1];
        s.direction[5] = r[2] * c[0] - r[0] * c[2];
        s.direction[8] = r[0] * c[1] - r[1] * c[0];
        out.push_back(std::move(s));
    }
    if (out.empty()) throw InputError(dir + ": no DICOM series found");
    std::stable_sort(
        out.begin(), out.end(), [](const DicomSeriesInfo& a, const DicomSeriesInfo& b) {
            return a.files.size() > b.files.size();
        });
    for (auto& s : out) {
        std::vector<SliceHeader> headers;
        std::vector<double> z;
        try {
            s.sliceSpacing = checkSliceSpacing(dir, s.files, headers, z);
        } catch (const InputError&) {
            s.sliceSpacing = 0;  // reported as uneven; reading it says why
        }
    }
    return out;
}

namespace {

// Linear interpolation between neighbouring slices onto slices `spacing` apart from the first
// position: the uniform grid --resample asks for. Slice positions ascend or descend with
// the file order; both work.
DenseImage
resampleSlices(const DenseImage& stack, const std::vector<double>& z, double spacing)
{
    const double sign = z.back() >= z.front() ? 1.0 : -1.0;
    const double length = std::abs(z.back() - z.front());
    const int count = int(std::floor(length / spacing + 1e-6)) + 1;
    DenseImage out = stack;
    out.dims[2] = count;
    out.geometry.spacing[2] = spacing;
    const std::size_t plane = std::size_t(stack.dims[0]) * stack.dims[1];
    out.values.assign(plane * std::size_t(count), 0.0f);
    std::size_t below = 0;
    for (int m = 0; m < count; ++m) {
        const double at = m * spacing;  // distance from the first slice
        while (below + 2 < z.size() && sign * (z[below + 1] - z.front()) < at) ++below;
        const double z0 = sign * (z[below] - z.front()), z1 = sign * (z[below + 1] - z.front());
        const double w = std::clamp((at - z0) / (z1 - z0), 0.0, 1.0);
        const float* a = &stack.values[plane * below];
        const float* b = &stack.values[plane * (below + 1)];
        float* o = &out.values[plane * std::size_t(m)];
        for (std::size_t i = 0; i < plane; ++i) o[i] = float((1.0 - w) * a[i] + w * b[i]);
    }
    return out;
}

// The series of `dir` a read takes, its slices checked for position and size.
struct ChosenSeries
{
    DicomSeriesInfo series;
    std::string uidText;  ///< the UID, or "#N (no UID)"
    std::vector<SliceHeader> headers;
    std::vector<double> z;
    double sliceSpacing = 1;
};

ChosenSeries
chooseSeries(const std::string& dir, const std::string& uid, bool resample)
{
    auto all = listDicomSeries(dir);
    std::size_t chosen = 0;
    if (!uid.empty()) {
        // A UID, or the series' number in `vdbmesh info`'s list (anonymised data often has
        // empty UIDs).
        chosen = all.size();
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all[i].uid == uid || std::to_string(i + 1) == uid) chosen = i;
        }
        if (chosen == all.size())
            throw InputError(dir + ": no series " + uid + " (see `vdbmesh info " + dir + "`)");
    }
    ChosenSeries out;
    out.series = std::move(all[chosen]);
    out.uidText =
        out.series.uid.empty() ? "#" + std::to_string(chosen + 1) + " (no UID)" : out.series.uid;
    out.sliceSpacing = checkSliceSpacing(dir, out.series.files, out.headers, out.z, resample);
    for (const auto& h : out.headers) {
        if (h.columns != out.headers[0].columns || h.rows != out.headers[0].rows) {
            throw InputError(dir + ": slices of series " + out.series.uid + " differ in size");
        }
    }
    return out;
}

// The slices of a series of single-frame files, one file at a time, each read as ITK's series
// reader reads it (an ImageFileReader of the output's type through GDCMImageIO); their pixel
// data checked beforehand (openDicomSlices).
class DicomFileSlices : public detail::SliceSource
{
public:
    DicomFileSlices(std::string dir, ChosenSeries series)
        : dir_(std::move(dir)), series_(std::move(series))
    {}

    void readSlice(float* out) override
    {
        const std::string& file = series_.series.files[next_++];
        auto reader = itk::ImageFileReader<FloatImage>::New();
        reader->SetImageIO(itk::GDCMImageIO::New());
        reader->SetFileName(file);
        try {
            reader->Update();
        } catch (const itk::ExceptionObject& e) {
            throw InputError(
                dir_ + ": cannot read series " + series_.series.uid + " (" + firstLine(e) + ")");
        }
        const FloatImage& slice = *reader->GetOutput();
        const auto size = slice.GetLargestPossibleRegion().GetSize();
        if (int(size[0]) != series_.series.columns || int(size[1]) != series_.series.rows ||
            size[2] != 1) {
            throw InputError(dir_ + ": " + std::filesystem::path(file).filename().string() +
                " is not one slice of the series' size");
        }
        std::copy_n(slice.GetBufferPointer(), size[0] * size[1], out);
    }

private:
    std::string dir_;
    ChosenSeries series_;
    std::size_t next_ = 0;
};

}  // namespace

DenseImage
readDicomSeries(
    const std::string& dir, const std::string& uid, bool resample, std::string* chosenUid)
{
    const ChosenSeries chosen = chooseSeries(dir, uid, resample);
    const DicomSeriesInfo* series = &chosen.series;
    if (chosenUid) *chosenUid = chosen.uidText;
    const std::size_t voxels =
        std::size_t(series->columns) * std::size_t(series->rows) * series->files.size();
    requireMemoryFor(dir, voxels);
    for (const auto& file : series->files) detail::checkDicomPixelData(file);

    auto reader = itk::ImageSeriesReader<FloatImage>::New();
    auto io = itk::GDCMImageIO::New();
    reader->SetImageIO(io);
    reader->SetFileNames(series->files);
    try {
        reader->Update();
    } catch (const itk::ExceptionObject& e) {
        throw InputError(dir + ": cannot read series " + series->uid + " (" + firstLine(e) + ")");
    }
    DenseImage image = detail::fromItkImage(*reader->GetOutput());
    // ITK takes the slice spacing from the slice positions too; the checked median is exact.
    image.geometry.spacing[2] = chosen.sliceSpacing;
    if (resample && chosen.z.size() >= 2)
        return resampleSlices(image, chosen.z, chosen.sliceSpacing);
    return image;
}

namespace detail {

DicomSlices
openDicomSlices(const std::string& dir, const std::string& uid, std::size_t heldSlices)
{
    ChosenSeries chosen = chooseSeries(dir, uid, /*resample=*/false);
    const DicomSeriesInfo& series = chosen.series;
    DicomSlices out;
    out.chosenUid = chosen.uidText;
    const bool singleFrames = std::all_of(chosen.headers.begin(), chosen.headers.end(),
        [](const SliceHeader& h) { return h.frames == 1; });
    if (!singleFrames) {  // read whole, as readDicomSeries() reads it
        DenseImage image = readDicomSeries(dir, uid, false, nullptr);
        out.header.dims = image.dims;
        out.header.geometry = image.geometry;
        out.slices = std::make_unique<DenseSlices>(std::move(image));
        out.whole = true;
        return out;
    }
    const std::size_t slice = std::size_t(series.columns) * std::size_t(series.rows);
    requireMemoryFor(dir, slice * std::min(heldSlices, series.files.size()));
    // Every file's pixel data checked before any is decoded, as readDicomSeries() does: a file
    // cut short fails at once, not after the slices before it are read (and their decoder's
    // memory taken).
    for (const auto& file : series.files) detail::checkDicomPixelData(file);
    // The geometry of readDicomSeries(): its series reader's, from the files' headers alone.
    auto reader = itk::ImageSeriesReader<FloatImage>::New();
    reader->SetImageIO(itk::GDCMImageIO::New());
    reader->SetFileNames(series.files);
    try {
        reader->UpdateOutputInformation();
    } catch (const itk::ExceptionObject& e) {
        throw InputError(dir + ": cannot read series " + series.uid + " (" + firstLine(e) + ")");
    }
    const FloatImage& info = *reader->GetOutput();
    for (int a = 0; a < 3; ++a) {
        out.header.dims[a] = int(info.GetLargestPossibleRegion().GetSize()[a]);
        out.header.geometry.origin[a] = info.GetOrigin()[a];
        out.header.geometry.spacing[a] = info.GetSpacing()[a];
        for (int b = 0; b < 3; ++b)
            out.header.geometry.direction[3 * a + b] = info.GetDirection()[a][b];
    }
    out.header.geometry.spacing[2] = chosen.sliceSpacing;
    out.slices = std::make_unique<DicomFileSlices>(dir, std::move(chosen));
    return out;
}

}  // namespace detail

}  // namespace vdbmesh
