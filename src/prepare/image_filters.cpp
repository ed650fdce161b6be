#include "vdbmesh/prepare/image_filters.h"

#include "vdbmesh/util/errors.h"

#include "read/itk_image.h"

#include <itkBinaryBallStructuringElement.h>
#include <itkBinaryMorphologicalClosingImageFilter.h>
#include <itkBinaryMorphologicalOpeningImageFilter.h>
#include <itkImage.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>

#include <algorithm>
#include <cmath>

namespace vdbmesh {

DenseImage
cropImage(const DenseImage& image, std::array<int, 3> lo, std::array<int, 3> hi)
{
    for (int a = 0; a < 3; ++a) {
        if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
        lo[a] = std::max(lo[a], 0);
        hi[a] = std::min(hi[a], image.dims[a] - 1);
        if (lo[a] > hi[a])
            throw ParameterError(
                "prepare.roiIndex", "", "{prepare.roiIndex} does not overlap the scan");
    }
    DenseImage out;
    out.dims = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
    out.geometry = image.geometry;
    out.geometry.origin = image.geometry.indexToWorld(lo[0], lo[1], lo[2]);
    out.values.resize(out.voxelCount());
    for (int k = 0; k < out.dims[2]; ++k)
        for (int j = 0; j < out.dims[1]; ++j)
            for (int i = 0; i < out.dims[0]; ++i)
                out.values[out.index(i, j, k)] =
                    image.values[image.index(i + lo[0], j + lo[1], k + lo[2])];
    return out;
}

void
worldBoxToIndexBox(const DenseImage& image, const std::array<double, 3>& a,
    const std::array<double, 3>& b, std::array<int, 3>& lo, std::array<int, 3>& hi)
{
    lo = {1 << 30, 1 << 30, 1 << 30};
    hi = {-(1 << 30), -(1 << 30), -(1 << 30)};
    for (int corner = 0; corner < 8; ++corner) {
        const std::array<double, 3> p{
            corner & 1 ? b[0] : a[0], corner & 2 ? b[1] : a[1], corner & 4 ? b[2] : a[2]};
        const auto idx = image.geometry.worldToIndex(p);
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], int(std::ceil(idx[c] - 1e-9)));
            hi[c] = std::max(hi[c], int(std::floor(idx[c] + 1e-9)));
        }
    }
}

DenseImage
resampleImage(const DenseImage& image, const std::array<double, 3>& spacing)
{
    DenseImage out;
    out.geometry = image.geometry;
    out.geometry.spacing = spacing;
    for (int a = 0; a < 3; ++a) {
        if (!(spacing[a] > 0))
            throw ParameterError("prepare.voxelSizeMm", parameterValue(spacing[a]),
                "{prepare.voxelSizeMm} must be positive");
        const double extent = (image.dims[a] - 1) * image.geometry.spacing[a];
        out.dims[a] = std::max(1, int(std::floor(extent / spacing[a] + 1e-9)) + 1);
    }
    out.values.resize(out.voxelCount());
    // Same direction and first voxel: index i of the new grid is index i * s'/s of the old.
    for (int k = 0; k < out.dims[2]; ++k) {
        for (int j = 0; j < out.dims[1]; ++j) {
            for (int i = 0; i < out.dims[0]; ++i) {
                const double x[3] = {i * spacing[0] / image.geometry.spacing[0],
                    j * spacing[1] / image.geometry.spacing[1],
                    k * spacing[2] / image.geometry.spacing[2]};
                int i0[3];
                double w[3];
                for (int a = 0; a < 3; ++a) {
                    i0[a] = std::min(int(std::floor(x[a])), std::max(image.dims[a] - 2, 0));
                    w[a] = image.dims[a] > 1 ? std::clamp(x[a] - i0[a], 0.0, 1.0) : 0.0;
                }
                double v = 0;
                for (int c = 0; c < 8; ++c) {
                    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
                    const double weight =
                        (dx ? w[0] : 1 - w[0]) * (dy ? w[1] : 1 - w[1]) * (dz ? w[2] : 1 - w[2]);
                    if (weight == 0) continue;
                    v += weight *
                        image.values[image.index(std::min(i0[0] + dx, image.dims[0] - 1),
                            std::min(i0[1] + dy, image.dims[1] - 1),
                            std::min(i0[2] + dz, image.dims[2] - 1))];
                }
                out.values[out.index(i, j, k)] = float(v);
            }
        }
    }
    return out;
}

DenseImage
smoothImage(const DenseImage& image, double sigmaMm)
{
    if (!(sigmaMm > 0))
        throw ParameterError("prepare.smoothSigmaMm", parameterValue(sigmaMm),
            "{prepare.smoothSigmaMm} must be positive (mm)");
    using Image = itk::Image<float, 3>;
    auto filter = itk::SmoothingRecursiveGaussianImageFilter<Image, Image>::New();
    filter->SetInput(detail::toItkImage<float>(image, image.values.data()));
    filter->SetSigma(sigmaMm);
    filter->Update();
    DenseImage out = image;
    const float* v = filter->GetOutput()->GetBufferPointer();
    std::copy(v, v + out.voxelCount(), out.values.begin());
    return out;
}

std::vector<std::uint8_t>
closeOrOpenMask(const DenseImage& grid, const std::vector<std::uint8_t>& mask, int radius)
{
    using Mask = itk::Image<std::uint8_t, 3>;
    using Ball = itk::BinaryBallStructuringElement<std::uint8_t, 3>;
    Ball ball;
    ball.SetRadius(itk::SizeValueType(std::abs(radius)));
    ball.CreateStructuringElement();
    auto input = detail::toItkImage<std::uint8_t>(grid, mask.data());
    Mask::Pointer result;
    if (radius > 0) {
        auto close = itk::BinaryMorphologicalClosingImageFilter<Mask, Mask, Ball>::New();
        close->SetInput(input);
        close->SetKernel(ball);
        close->SetForegroundValue(1);
        close->Update();
        result = close->GetOutput();
    } else {
        auto open = itk::BinaryMorphologicalOpeningImageFilter<Mask, Mask, Ball>::New();
        open->SetInput(input);
        open->SetKernel(ball);
        open->SetForegroundValue(1);
        open->SetBackgroundValue(0);
        open->Update();
        result = open->GetOutput();
    }
    const std::uint8_t* v = result->GetBufferPointer();
    return std::vector<std::uint8_t>(v, v + grid.voxelCount());
}

}  // namespace vdbmesh
