// ITK is kept to this file and dicom_series.cpp: its headers are heavy and its exceptions are
// translated here into one-line errors that name the file.
#include "vdbmesh/read/image_io.h"

#include "read/dicom_pixel_check.h"
#include "read/itk_image.h"
#include "read/metaimage_header.h"
#include "read/metaimage_slices.h"
#include "read/nifti_raw_check.h"
#include "read/nifti_sform.h"
#include "read/nifti_slices.h"
#include "read/nrrd_header.h"
#include "read/nrrd_slices.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/memory_guard.h"

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageIOFactory.h>
#include <itkImportImageFilter.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace vdbmesh {

namespace {

using FloatImage = itk::Image<float, 3>;
namespace fs = std::filesystem;

// One line of ITK's multi-line exception text: the description.
std::string
itkReason(const itk::ExceptionObject& e)
{
    std::string d = e.GetDescription();
    while (!d.empty() && (d.back() == '\n' || d.back() == ' ')) d.pop_back();
    const auto nl = d.find('\n');
    return nl == std::string::npos ? d : d.substr(0, nl);
}

std::string
dimsText(const std::vector<std::size_t>& dims)
{
    std::string s;
    for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? "x" : "") + std::to_string(dims[i]);
    return s;
}

// Refuses what vdbmesh cannot mesh by its size alone.
void
checkDimensions(const std::string& path, const std::vector<std::size_t>& dims)
{
    if (dims.size() < 3) {
        throw InputError(path + ": is a " + std::to_string(dims.size()) + "D image (" +
            dimsText(dims) + "); vdbmesh needs a 3D volume");
    }
    for (std::size_t d = 3; d < dims.size(); ++d) {
        if (dims[d] != 1) {
            throw InputError(path + ": is a " + std::to_string(dims.size()) + "D image (" +
                dimsText(dims) + "); vdbmesh needs one 3D volume: extract it first");
        }
    }
    std::size_t voxels = 1;
    for (const std::size_t d : dims) voxels *= d;
    if (voxels == 0) throw InputError(path + ": has no voxels (" + dimsText(dims) + ")");
}

// `heldSlices`: 0 when the whole image is read, else how many slices' worth of memory
// (kBytesPerScanVoxel a voxel) a slice-by-slice read holds at once.
void
checkMemory(const std::string& path, const std::array<int, 3>& dims, std::size_t heldSlices)
{
    const std::size_t slice = std::size_t(dims[0]) * std::size_t(dims[1]);
    const std::size_t voxels = slice * std::size_t(dims[2]);
    requireMemoryFor(path, heldSlices ? std::min(voxels, slice * heldSlices) : voxels);
}

// A NIfTI header whose orientation ITK refuses, read by vdbmesh (nifti_sform.h says why ITK
// refuses and what is read instead). Only voxel types NiftiSliceReader converts as ITK does
// are read this way; the rest stays refused.
ImageHeader
ownNiftiHeader(const std::string& path, const std::string& itkRefusal, std::size_t heldSlices)
{
    std::unique_ptr<gzFile_s, decltype(&gzclose)> f(gzopen(path.c_str(), "rb"), &gzclose);
    if (!f) throw InputError(path + ": cannot open for reading");
    const auto layout = detail::readNiftiLayout(path, f.get());
    if (!layout) throw InputError(path + ": cannot read the image header (" + itkRefusal + ")");
    std::vector<std::size_t> dims(std::size_t(std::max(layout->rank, 1)), 1);
    for (std::size_t d = 0; d < dims.size() && d < 3; ++d) dims[d] = std::size_t(layout->dims[d]);
    if (dims.size() > 3) dims.back() = std::size_t(layout->voxels / (dims[0] * dims[1] * dims[2]));
    checkDimensions(path, dims);
    if (!detail::NiftiSliceReader(path).convertible()) {
        throw InputError(path + ": cannot read the image header (" + itkRefusal +
            "; vdbmesh reads such a file itself only for integer or float voxels without "
            "complex scaling, and NIfTI datatype " +
            std::to_string(layout->datatype) + " is not one)");
    }
    ImageHeader header;
    header.dims = layout->dims;
    const detail::SformGeometry sform = detail::sformGeometry(path, *layout);
    header.geometry = sform.geometry;
    header.geometryNote = sform.note;
    checkMemory(path, header.dims, heldSlices);
    return header;
}

// An NRRD header ITK refuses for `spacings` beside `space`, read by vdbmesh (nrrd_header.h).
ImageHeader
ownNrrdHeader(const std::string& path, const detail::NrrdHeader& nrrd,
    const std::string& itkRefusal, std::size_t heldSlices)
{
    std::vector<std::size_t> dims(nrrd.sizes.begin(), nrrd.sizes.end());
    checkDimensions(path, dims);
    if (!detail::NrrdSliceReader(path, nrrd).convertible()) {
        throw InputError(path + ": cannot read the image header (" + itkRefusal +
            "; vdbmesh reads such a file itself only for raw or gzip integer or float voxels, "
            "and this is " +
            nrrd.encoding + " " + nrrd.type + ")");
    }
    ImageHeader header;
    for (int a = 0; a < 3; ++a) header.dims[a] = int(dims[std::size_t(a)]);
    header.geometry = detail::nrrdGeometry(path, nrrd, header.geometryNote);
    checkMemory(path, header.dims, heldSlices);
    return header;
}

// ITK's factory chooses a reader by the file's bytes, not its name: a .mha holding a DICOM
// file went to GDCM, whose probe alone runs openjpeg on the pixel data (a fuzz finding: past
// vdbmesh's MetaImage check into a decoder that leaks on bad data). A name that says NIfTI,
// MetaImage or NRRD gets that reader, or a refusal; other names go to the factory.
itk::ImageIOBase::Pointer
imageIoFor(const std::string& path)
{
    itk::ImageIOBase::Pointer io;
    const char* format = nullptr;
    if (detail::isNiftiPath(path)) {
        io = itk::NiftiImageIO::New();
        format = "NIfTI";
    } else if (detail::isMetaImagePath(path)) {
        io = itk::MetaImageIO::New();
        format = "MetaImage";
    } else if (detail::isNrrdPath(path)) {
        io = itk::NrrdImageIO::New();
        format = "NRRD";
    } else {
        io = itk::ImageIOFactory::CreateImageIO(
            path.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
        if (!io) throw InputError(path + ": unknown or unreadable image format");
        return io;
    }
    if (!io->CanReadFile(path.c_str()))
        throw InputError(path + ": is not a " + format + " file, as its name says");
    return io;
}

// Reads the header only and refuses what vdbmesh cannot mesh, before any voxel is allocated.
ImageHeader
checkHeader(const std::string& path, std::size_t heldSlices = 0)
{
    const auto io = imageIoFor(path);
    io->SetFileName(path);
    try {
        io->ReadImageInformation();
    } catch (const itk::ExceptionObject& e) {
        const std::string reason = itkReason(e);
        if (detail::isNiftiPath(path) && detail::isOrientationRefusal(reason))
            return ownNiftiHeader(path, reason, heldSlices);
        if (detail::isNrrdPath(path)) {
            const auto nrrd = detail::readNrrdHeader(path);
            if (nrrd && detail::itkRefusesSpacing(*nrrd))
                return ownNrrdHeader(path, *nrrd, reason, heldSlices);
        }
        throw InputError(path + ": cannot read the image header (" + reason + ")");
    }
    std::vector<std::size_t> dims;
    for (unsigned d = 0; d < io->GetNumberOfDimensions(); ++d) dims.push_back(io->GetDimensions(d));
    checkDimensions(path, dims);
    if (io->GetNumberOfComponents() != 1) {
        throw InputError(path + ": has " + std::to_string(io->GetNumberOfComponents()) +
            " components per voxel; vdbmesh needs a scalar image");
    }
    for (int a = 0; a < 3; ++a) {
        const double s = io->GetSpacing(unsigned(a));
        if (!(s > 0) || !std::isfinite(s)) {
            std::ostringstream m;
            m << path << ": voxel spacing along axis " << a << " is " << s
              << "; it must be positive";
            throw InputError(m.str());
        }
    }
    // As itk::ImageFileReader::GenerateOutputInformation fills the image's geometry.
    ImageHeader header;
    for (unsigned a = 0; a < 3; ++a) {
        header.dims[a] = int(io->GetDimensions(a));
        header.geometry.origin[a] = io->GetOrigin(a);
        header.geometry.spacing[a] = io->GetSpacing(a);
        const std::vector<double> axis = io->GetDirection(a);
        for (unsigned r = 0; r < 3; ++r) header.geometry.direction[3 * r + a] = axis[r];
    }
    checkMemory(path, header.dims, heldSlices);
    return header;
}

// The voxels of a file whose header vdbmesh read itself, slice by slice as ITK would convert
// them.
DenseImage
readOwnSlices(detail::SliceSource& reader, const ImageHeader& header)
{
    DenseImage image;
    image.dims = header.dims;
    image.geometry = header.geometry;
    image.values.resize(image.voxelCount());
    const std::size_t slice = std::size_t(image.dims[0]) * std::size_t(image.dims[1]);
    for (int z = 0; z < image.dims[2]; ++z) reader.readSlice(image.values.data() + slice * z);
    return image;
}

// `countCompressed` false leaves compressed MetaImage and gzip NRRD data to a slice reader,
// which counts them as it inflates them (rather than inflating them twice).
void
checkFileHeader(const std::string& path, bool countCompressed = true)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec))
        throw InputError(path + ": is a directory, expected an image file");
    // niftilib (inside ITK) looks for x.nii before x.nii.gz whatever it is given, so x.nii.gz
    // beside an x.nii would silently be read from the other file.
    if (path.size() > 7 && path.compare(path.size() - 7, 7, ".nii.gz") == 0) {
        const std::string twin = path.substr(0, path.size() - 3);
        if (fs::exists(twin, ec)) {
            throw InputError(path + ": " + fs::path(twin).filename().string() +
                " lies beside it and ITK's NIfTI reader would read that file instead; move or "
                "rename one of them");
        }
    }
    if (detail::isNiftiPath(path)) detail::checkNiftiHeader(path);
    if (detail::isMetaImagePath(path))
        detail::checkMetaImageData(path, detail::readMetaImageHeader(path), countCompressed);
    if (detail::isNrrdPath(path)) {
        std::string problem;
        const auto nrrd = detail::readNrrdHeader(path, &problem);
        if (!nrrd) throw InputError(path + ": is not an NRRD header vdbmesh can read: " + problem);
        detail::checkNrrdData(path, *nrrd, countCompressed);
    }
}

}  // namespace

void
silenceReaderWarnings()
{
    itk::Object::GlobalWarningDisplayOff();
}

void
checkFiniteValues(const std::string& what, const DenseImage& image)
{
    std::size_t bad = 0, first = 0;
    for (std::size_t i = 0; i < image.values.size(); ++i) {
        if (!std::isfinite(image.values[i])) {
            if (bad++ == 0) first = i;
        }
    }
    if (bad) {
        const std::size_t nx = std::size_t(image.dims[0]), ny = std::size_t(image.dims[1]);
        std::ostringstream s;
        s << what << ": " << bad << " voxel value(s) are NaN or infinite (the first at index "
          << first % nx << "," << (first / nx) % ny << "," << first / (nx * ny) << ")";
        throw InputError(s.str());
    }
}

DenseImage
readImage(const std::string& path, std::string* geometryNote)
{
    checkFileHeader(path);
    const ImageHeader header = checkHeader(path);
    if (detail::isNiftiPath(path)) detail::checkNiftiRaw(path);
    std::optional<detail::NrrdHeader> nrrd;
    if (detail::isNrrdPath(path)) nrrd = detail::readNrrdHeader(path);
    detail::checkDicomPixelData(path);  // a multi-frame DICOM file; others pass untouched
    if (geometryNote) *geometryNote = header.geometryNote;
    if (!header.geometryNote.empty()) {
        DenseImage image;
        if (nrrd) {
            detail::NrrdSliceReader reader(path, *nrrd);
            image = readOwnSlices(reader, header);
        } else {
            detail::NiftiSliceReader reader(path);
            image = readOwnSlices(reader, header);
        }
        checkFiniteValues(path, image);
        return image;
    }

    auto reader = itk::ImageFileReader<FloatImage>::New();
    reader->SetImageIO(imageIoFor(path));
    reader->SetFileName(path);
    try {
        reader->Update();
    } catch (const itk::ExceptionObject& e) {
        throw InputError(path + ": cannot read voxel data (" + itkReason(e) + ")");
    }
    DenseImage image = detail::fromItkImage(*reader->GetOutput());
    checkFiniteValues(path, image);
    return image;
}

ImageHeader
readImageHeader(const std::string& path, std::size_t heldSlices)
{
    checkFileHeader(path);
    return checkHeader(path, heldSlices);
}

namespace detail {

bool
hasImageSlices(const std::string& path)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    if (isNiftiPath(path)) return NiftiSliceReader(path).convertible();
    if (isMetaImagePath(path))
        return MetaImageSliceReader(path, readMetaImageHeader(path)).convertible();
    if (isNrrdPath(path)) {
        const auto nrrd = readNrrdHeader(path);
        return nrrd && NrrdSliceReader(path, *nrrd).convertible();
    }
    return false;
}

std::unique_ptr<SliceSource>
openImageSlices(const std::string& path, std::size_t heldSlices, ImageHeader& header)
{
    checkFileHeader(path, /*countCompressed=*/false);
    header = checkHeader(path, heldSlices);
    std::array<std::uint64_t, 3> dims{};
    std::unique_ptr<SliceSource> slices;
    if (isNiftiPath(path)) {
        auto nifti = std::make_unique<NiftiSliceReader>(path);
        if (nifti->convertible()) {
            for (int a = 0; a < 3; ++a) dims[std::size_t(a)] = std::uint64_t(nifti->dims()[a]);
            slices = std::move(nifti);
        }
    } else if (isMetaImagePath(path)) {
        auto meta = std::make_unique<MetaImageSliceReader>(path, readMetaImageHeader(path));
        if (meta->convertible()) {
            dims = meta->dims();
            slices = std::move(meta);
        }
    } else if (isNrrdPath(path)) {
        if (const auto nrrd = readNrrdHeader(path)) {
            auto reader = std::make_unique<NrrdSliceReader>(path, *nrrd);
            if (reader->convertible()) {
                dims = {reader->dims()[0], reader->dims()[1], reader->dims()[2]};
                slices = std::move(reader);
            }
        }
    }
    // A header ITK reads with other axes than the file's own order is read whole.
    for (int a = 0; a < 3 && slices; ++a) {
        if (dims[std::size_t(a)] != std::uint64_t(header.dims[a])) slices.reset();
    }
    return slices;
}

}  // namespace detail

bool
compressionIsChosen(const std::string& path)
{
    return detail::isMetaImagePath(path) || detail::isNrrdPath(path);
}

namespace {

// The voxels as T, rounded to the nearest; a value T cannot hold is refused, not clamped, so
// that a file never holds other values than the image.
template<typename T>
std::vector<T>
storedVoxels(const std::string& path, const DenseImage& image, VoxelType type)
{
    std::vector<T> stored(image.values.size());
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const double v = std::nearbyint(double(image.values[i]));
        if (!(v >= double(std::numeric_limits<T>::lowest()) &&
                v <= double(std::numeric_limits<T>::max()))) {
            throw OutputError(path + ": voxel " + std::to_string(i) + " holds " +
                std::to_string(image.values[i]) + ", which " + voxelTypeName(type) +
                " voxels cannot store");
        }
        stored[i] = T(v);
    }
    return stored;
}

template<typename T>
void
writeTypedImage(const std::string& path, const DenseImage& image, const T* voxels, bool compress)
{
    using TypedImage = itk::Image<T, 3>;
    auto importer = itk::ImportImageFilter<T, 3>::New();
    typename itk::ImportImageFilter<T, 3>::SizeType size;
    typename itk::ImportImageFilter<T, 3>::IndexType start;
    double origin[3], spacing[3];
    typename TypedImage::DirectionType direction;
    for (int a = 0; a < 3; ++a) {
        size[a] = itk::SizeValueType(image.dims[a]);
        start[a] = 0;
        origin[a] = image.geometry.origin[a];
        spacing[a] = image.geometry.spacing[a];
        for (int b = 0; b < 3; ++b) direction[a][b] = image.geometry.direction[3 * a + b];
    }
    typename itk::ImportImageFilter<T, 3>::RegionType region;
    region.SetSize(size);
    region.SetIndex(start);
    importer->SetRegion(region);
    importer->SetOrigin(origin);
    importer->SetSpacing(spacing);
    importer->SetDirection(direction);
    importer->SetImportPointer(const_cast<T*>(voxels), image.values.size(), false);

    // Two-file formats (.mhd + .raw, .nhdr + .raw) name their data file in the header, so the
    // files are written under their final names into a temporary folder beside the target and
    // moved out when complete.
    const fs::path target(path);
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const fs::path staging = folder /
        (".vdbmesh-partial-" + std::to_string(::getpid()) + "-" + target.filename().string());
    std::error_code ec;
    fs::remove_all(staging, ec);
    if (!fs::create_directory(staging, ec))
        throw OutputError(
            path + ": cannot write in " + folder.string() + " (" + ec.message() + ")");
    auto writer = itk::ImageFileWriter<TypedImage>::New();
    writer->SetFileName((staging / target.filename()).string());
    writer->SetInput(importer->GetOutput());
    writer->SetUseCompression(compress);
    try {
        writer->Update();
        for (const auto& f : fs::directory_iterator(staging))
            fs::rename(f.path(), folder / f.path().filename());
    } catch (const itk::ExceptionObject& e) {
        fs::remove_all(staging, ec);
        throw OutputError(path + ": cannot write image (" + itkReason(e) + ")");
    } catch (const fs::filesystem_error& e) {
        fs::remove_all(staging, ec);
        throw OutputError(
            path + ": cannot move the written image into place (" + e.code().message() + ")");
    }
    fs::remove_all(staging, ec);
}

}  // namespace

std::string
voxelTypeName(VoxelType type)
{
    switch (type) {
        case VoxelType::INT16:
            return "int16";
        case VoxelType::UINT8:
            return "uint8";
        default:
            return "float";
    }
}

VoxelType
parseVoxelType(const std::string& name)
{
    for (VoxelType t : {VoxelType::FLOAT32, VoxelType::INT16, VoxelType::UINT8}) {
        if (name == voxelTypeName(t)) return t;
    }
    throw std::invalid_argument(
        "unknown voxel type '" + name + "' (expected float, int16 or uint8)");
}

void
writeImage(const std::string& path, const DenseImage& image, bool compress, VoxelType type)
{
    switch (type) {
        case VoxelType::INT16: {
            const auto voxels = storedVoxels<std::int16_t>(path, image, type);
            writeTypedImage(path, image, voxels.data(), compress);
            break;
        }
        case VoxelType::UINT8: {
            const auto voxels = storedVoxels<std::uint8_t>(path, image, type);
            writeTypedImage(path, image, voxels.data(), compress);
            break;
        }
        default:
            writeTypedImage(path, image, image.values.data(), compress);
    }
}

}  // namespace vdbmesh
