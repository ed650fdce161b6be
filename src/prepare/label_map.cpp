#include "vdbmesh/prepare/label_map.h"

#include "read/itk_image.h"

#include <itkImage.h>
#include <itkImportImageFilter.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>

#include <algorithm>
#include <cmath>

namespace vdbmesh {

namespace {

using MaskImage = itk::Image<unsigned char, 3>;
using DistanceImage = itk::Image<float, 3>;

DistanceImage::Pointer
maurer(const DenseImage& grid, const std::vector<std::uint8_t>& mask, unsigned char inside)
{
    std::vector<unsigned char> side(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) side[i] = mask[i] == inside ? 1 : 0;
    auto image = detail::toItkImage<unsigned char>(grid, side.data());
    auto filter = itk::SignedMaurerDistanceMapImageFilter<MaskImage, DistanceImage>::New();
    filter->SetInput(image);
    filter->SetInsideIsPositive(true);
    filter->SetUseImageSpacing(true);
    filter->SetSquaredDistance(false);
    filter->SetBackgroundValue(0);
    filter->Update();
    return filter->GetOutput();
}

}  // namespace

std::vector<std::int32_t>
labelsOnGrid(const DenseImage& labels, const DenseImage& grid)
{
    std::vector<std::int32_t> out(grid.voxelCount(), 0);
    for (int k = 0; k < grid.dims[2]; ++k) {
        for (int j = 0; j < grid.dims[1]; ++j) {
            for (int i = 0; i < grid.dims[0]; ++i) {
                const auto idx = labels.geometry.worldToIndex(grid.geometry.indexToWorld(i, j, k));
                long l[3];
                bool in = true;
                for (int a = 0; a < 3; ++a) {
                    l[a] = std::lround(idx[a]);
                    in = in && l[a] >= 0 && l[a] < labels.dims[a];
                }
                if (in)
                    out[grid.index(i, j, k)] = std::int32_t(
                        std::lround(labels.values[labels.index(int(l[0]), int(l[1]), int(l[2]))]));
            }
        }
    }
    return out;
}

DenseImage
signedDistanceOfMask(const DenseImage& grid, const std::vector<std::uint8_t>& mask)
{
    // Each map is zero on the boundary voxels of its own side; the average of the two is
    // symmetric: +h/2 on the inside boundary voxels, -h/2 on the outside ones.
    const auto in = maurer(grid, mask, 1);
    const auto out = maurer(grid, mask, 0);
    DenseImage field;
    field.dims = grid.dims;
    field.geometry = grid.geometry;
    field.values.resize(grid.voxelCount());
    const float* a = in->GetBufferPointer();
    const float* b = out->GetBufferPointer();
    for (std::size_t i = 0; i < field.values.size(); ++i) field.values[i] = 0.5f * (a[i] - b[i]);
    return field;
}

void
assignElementLabels(VolumeMesh& mesh, const DenseImage& grid,
    const std::vector<std::int32_t>& labels, const std::vector<std::int32_t>& chosen)
{
    mesh.elementLabel.clear();
    mesh.elementLabel.reserve(mesh.elementCount());
    auto isChosen = [&](std::int32_t l) {
        return std::find(chosen.begin(), chosen.end(), l) != chosen.end();
    };
    auto labelAt = [&](const std::uint32_t* nodes, int n) {
        std::array<double, 3> c{0, 0, 0};
        for (int i = 0; i < n; ++i)
            for (int a = 0; a < 3; ++a) c[a] += mesh.nodes[3 * nodes[i] + a] / n;
        const auto idx = grid.geometry.worldToIndex(c);
        std::int32_t best = chosen.front();
        double bestDistance = 1e300;
        for (int r = 0; r <= 2 && bestDistance == 1e300; ++r) {
            for (int dz = -r; dz <= r; ++dz)
                for (int dy = -r; dy <= r; ++dy)
                    for (int dx = -r; dx <= r; ++dx) {
                        const long x = std::lround(idx[0]) + dx, y = std::lround(idx[1]) + dy,
                                   z = std::lround(idx[2]) + dz;
                        if (x < 0 || y < 0 || z < 0 || x >= grid.dims[0] || y >= grid.dims[1] ||
                            z >= grid.dims[2])
                            continue;
                        const std::int32_t l = labels[grid.index(int(x), int(y), int(z))];
                        if (!isChosen(l)) continue;
                        const double d = (x - idx[0]) * (x - idx[0]) + (y - idx[1]) * (y - idx[1]) +
                            (z - idx[2]) * (z - idx[2]);
                        if (d < bestDistance) {
                            bestDistance = d;
                            best = l;
                        }
                    }
        }
        return best;
    };
    for (std::size_t e = 0; e < mesh.hexCount(); ++e)
        mesh.elementLabel.push_back(labelAt(&mesh.hexes[8 * e], 8));
    for (std::size_t e = 0; e < mesh.tetCount(); ++e)
        mesh.elementLabel.push_back(labelAt(&mesh.tets[4 * e], 4));
    for (std::size_t e = 0; e < mesh.pyramidCount(); ++e)
        mesh.elementLabel.push_back(labelAt(&mesh.pyramids[5 * e], 5));
}

}  // namespace vdbmesh
