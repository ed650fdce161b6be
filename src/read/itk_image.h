/// @file itk_image.h
/// @brief DenseImage <-> itk::Image, geometry included, for the files that use ITK filters.
#pragma once

#include "vdbmesh/read/dense_image.h"

#include <itkImage.h>

#include <algorithm>

namespace vdbmesh::detail {

/// @brief A new ITK image with `grid`'s size and geometry holding a copy of `values`.
template<typename T>
typename itk::Image<T, 3>::Pointer
toItkImage(const DenseImage& grid, const T* values)
{
    using Image = itk::Image<T, 3>;
    auto image = Image::New();
    typename Image::SizeType size;
    typename Image::SpacingType spacing;
    typename Image::PointType origin;
    typename Image::DirectionType direction;
    for (int a = 0; a < 3; ++a) {
        size[a] = itk::SizeValueType(grid.dims[a]);
        spacing[a] = grid.geometry.spacing[a];
        origin[a] = grid.geometry.origin[a];
        for (int b = 0; b < 3; ++b) direction[a][b] = grid.geometry.direction[3 * a + b];
    }
    image->SetRegions(size);
    image->SetSpacing(spacing);
    image->SetOrigin(origin);
    image->SetDirection(direction);
    image->Allocate();
    std::copy(values, values + grid.voxelCount(), image->GetBufferPointer());
    return image;
}

/// @brief A DenseImage with the size, geometry and (float) values of an ITK image.
template<typename ImageT>
DenseImage
fromItkImage(const ImageT& img)
{
    DenseImage image;
    for (int a = 0; a < 3; ++a) {
        image.dims[a] = int(img.GetLargestPossibleRegion().GetSize()[a]);
        image.geometry.origin[a] = img.GetOrigin()[a];
        image.geometry.spacing[a] = img.GetSpacing()[a];
        for (int b = 0; b < 3; ++b) image.geometry.direction[3 * a + b] = img.GetDirection()[a][b];
    }
    const auto* data = img.GetBufferPointer();
    image.values.assign(data, data + image.voxelCount());
    return image;
}

}  // namespace vdbmesh::detail
