// ITK is kept to this file: its headers are heavy and its exceptions are translated here into
// one-line errors that name the file.
#include "vdbmesh/image_io.h"

#include "vdbmesh/atomic_file.h"

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImportImageFilter.h>

#include <filesystem>
#include <stdexcept>

namespace vdbmesh {

namespace {

using FloatImage = itk::Image<float, 3>;

// One line of ITK's multi-line exception text: the description.
std::string
itkReason(const itk::ExceptionObject& e)
{
    std::string d = e.GetDescription();
    while (!d.empty() && (d.back() == '\n' || d.back() == ' ')) d.pop_back();
    const auto nl = d.find('\n');
    return nl == std::string::npos ? d : d.substr(0, nl);
}

}  // namespace

DenseImage
readImage(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
    if (fs::is_directory(path, ec)) throw std::runtime_error(path + ": is a directory, expected an image file");

    auto reader = itk::ImageFileReader<FloatImage>::New();
    reader->SetFileName(path);
    try {
        reader->UpdateOutputInformation();
    } catch (const itk::ExceptionObject& e) {
        throw std::runtime_error(path + ": not a readable image (" + itkReason(e) + ")");
    }
    FloatImage* info = reader->GetOutput();
    const auto region = info->GetLargestPossibleRegion();
    DenseImage image;
    std::size_t voxels = 1;
    for (int a = 0; a < 3; ++a) {
        image.dims[a] = int(region.GetSize()[a]);
        voxels *= region.GetSize()[a];
        image.geometry.origin[a] = info->GetOrigin()[a];
        image.geometry.spacing[a] = info->GetSpacing()[a];
        if (!(image.geometry.spacing[a] > 0)) {
            throw std::runtime_error(path + ": voxel spacing " +
                                     std::to_string(image.geometry.spacing[a]) + " is not positive");
        }
        for (int b = 0; b < 3; ++b) image.geometry.direction[3 * a + b] = info->GetDirection()[a][b];
    }
    // Refuse sizes a header may claim but no scan has, before allocating anything: 2^34
    // voxels (64 GiB of floats) is far above any CT this machine class can hold.
    constexpr std::size_t kMaxVoxels = std::size_t(1) << 34;
    if (voxels == 0 || voxels > kMaxVoxels) {
        throw std::runtime_error(path + ": header claims " + std::to_string(image.dims[0]) + "x" +
                                 std::to_string(image.dims[1]) + "x" + std::to_string(image.dims[2]) +
                                 " voxels, which is empty or too large");
    }
    try {
        reader->Update();
    } catch (const itk::ExceptionObject& e) {
        throw std::runtime_error(path + ": cannot read voxel data (" + itkReason(e) + ")");
    }
    const float* data = reader->GetOutput()->GetBufferPointer();
    image.values.assign(data, data + voxels);
    return image;
}

void
writeImage(const std::string& path, const DenseImage& image)
{
    auto importer = itk::ImportImageFilter<float, 3>::New();
    itk::ImportImageFilter<float, 3>::SizeType size;
    itk::ImportImageFilter<float, 3>::IndexType start;
    double origin[3], spacing[3];
    FloatImage::DirectionType direction;
    for (int a = 0; a < 3; ++a) {
        size[a] = itk::SizeValueType(image.dims[a]);
        start[a] = 0;
        origin[a] = image.geometry.origin[a];
        spacing[a] = image.geometry.spacing[a];
        for (int b = 0; b < 3; ++b) direction[a][b] = image.geometry.direction[3 * a + b];
    }
    itk::ImportImageFilter<float, 3>::RegionType region;
    region.SetSize(size);
    region.SetIndex(start);
    importer->SetRegion(region);
    importer->SetOrigin(origin);
    importer->SetSpacing(spacing);
    importer->SetDirection(direction);
    importer->SetImportPointer(const_cast<float*>(image.values.data()), image.values.size(), false);

    if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".mhd") == 0) {
        throw std::runtime_error(path + ": .mhd writes a second data file; write .mha (one file) instead");
    }
    AtomicFile out(path);
    auto writer = itk::ImageFileWriter<FloatImage>::New();
    // ITK picks the format from the name, so the temporary keeps the extension.
    writer->SetFileName(out.temporaryPath());
    writer->SetInput(importer->GetOutput());
    writer->SetUseCompression(true);
    try {
        writer->Update();
    } catch (const itk::ExceptionObject& e) {
        throw std::runtime_error(path + ": cannot write image (" + itkReason(e) + ")");
    }
    out.commit();
}

}  // namespace vdbmesh
