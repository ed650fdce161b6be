/// @file random_scan.h
/// @brief A random CT-like scan written by ITK in any format it writes (compressed where the
/// format can be): the input of the tests that compare two ways of reading one file.
#pragma once

#include <itkImage.h>
#include <itkImageFileWriter.h>

#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace vdbmesh::test {

// Random blobs of bone (with cavities and islands) in noisy soft tissue, in air, with a
// geometry that is neither axis-aligned in sign nor unit in spacing.
template<typename T>
void
writeRandomScan(const std::string& path, std::array<int, 3> dims, unsigned seed, double slope,
    double inter, bool compress = false)
{
    using Image = itk::Image<T, 3>;
    auto image = Image::New();
    typename Image::SizeType size;
    for (int a = 0; a < 3; ++a) size[a] = itk::SizeValueType(dims[a]);
    image->SetRegions(size);
    typename Image::SpacingType spacing;
    spacing[0] = 0.75, spacing[1] = 0.5, spacing[2] = 1.25;
    image->SetSpacing(spacing);
    typename Image::DirectionType direction;
    direction.SetIdentity();
    direction[0][0] = -1, direction[1][1] = -1;
    image->SetDirection(direction);
    typename Image::PointType origin;
    origin[0] = -10.5, origin[1] = 20.25, origin[2] = -800.0;
    image->SetOrigin(origin);
    image->Allocate();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    struct Blob
    {
        double x, y, z, r;
    };
    std::vector<Blob> blobs;
    for (int b = 0; b < 6; ++b)
        blobs.push_back(
            {unit(rng) * dims[0], unit(rng) * dims[1], unit(rng) * dims[2], 1 + unit(rng) * 6});
    T* v = image->GetBufferPointer();
    for (int k = 0; k < dims[2]; ++k) {
        for (int j = 0; j < dims[1]; ++j) {
            for (int i = 0; i < dims[0]; ++i) {
                double hu = -1000;  // air outside a body that fills most of the box
                if (std::hypot(i - dims[0] / 2.0, j - dims[1] / 2.0) < 0.45 * dims[0])
                    hu = 40 + 60 * (unit(rng) - 0.5);
                for (const auto& b : blobs) {
                    const double d = std::sqrt(
                        (i - b.x) * (i - b.x) + (j - b.y) * (j - b.y) + (k - b.z) * (k - b.z));
                    if (d < b.r)
                        hu = d < 0.4 * b.r ? 0 : 400 + 600 * unit(rng);  // a shell round a cavity
                }
                v[i + std::size_t(dims[0]) * (j + std::size_t(dims[1]) * k)] =
                    T(std::lround((hu - inter) / slope));
            }
        }
    }
    auto writer = itk::ImageFileWriter<Image>::New();
    writer->SetFileName(path);
    writer->SetInput(image);
    writer->SetUseCompression(compress);
    writer->Update();
    // NIfTI says how to scale (scl_slope and scl_inter: bytes 112 and 116 of the header); other
    // formats keep the stored values, (HU - inter) / slope.
    if ((slope != 1 || inter != 0) && path.size() > 4 && path.substr(path.size() - 4) == ".nii") {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        const float s = float(slope), c = float(inter);
        f.seekp(112);
        f.write(reinterpret_cast<const char*>(&s), 4);
        f.write(reinterpret_cast<const char*>(&c), 4);
    }
}

}  // namespace vdbmesh::test
