/// @file scan_geometry.h
/// @brief Index space to world millimetres, exactly as ITK defines a scan's physical space.
#pragma once

#include <array>

namespace vdbmesh {

/// @brief Origin, spacing and direction of a scan, ITK's convention (LPS world, millimetres):
/// world = origin + direction * (spacing .* index). `direction` is row-major; its columns are
/// the world directions of the index axes.
struct ScanGeometry
{
    std::array<double, 3> origin{0, 0, 0};
    std::array<double, 3> spacing{1, 1, 1};
    std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};

    /// @brief World point of a (possibly fractional) index: the arithmetic of
    /// itk::ImageBase::TransformContinuousIndexToPhysicalPoint, in the same order, so points
    /// agree with ITK's to the last bit or two.
    std::array<double, 3> indexToWorld(double i, double j, double k) const
    {
        const double idx[3] = {i, j, k};
        std::array<double, 3> p{};
        for (int r = 0; r < 3; ++r) {
            double sum = 0.0;
            for (int c = 0; c < 3; ++c) sum += direction[3 * r + c] * spacing[c] * idx[c];
            p[r] = origin[r] + sum;
        }
        return p;
    }

    /// @brief Continuous index of a world point: the inverse of indexToWorld for the
    /// orthonormal direction matrices ITK images have (direction^T instead of its inverse).
    std::array<double, 3> worldToIndex(const std::array<double, 3>& p) const
    {
        std::array<double, 3> idx{};
        for (int c = 0; c < 3; ++c) {
            double s = 0.0;
            for (int r = 0; r < 3; ++r) s += direction[3 * r + c] * (p[r] - origin[r]);
            idx[c] = s / spacing[c];
        }
        return idx;
    }

    /// @brief Determinant of direction * diag(spacing); negative for a mirrored scan.
    double determinant() const
    {
        const auto& d = direction;
        const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
            d[2] * (d[3] * d[7] - d[4] * d[6]);
        return det * spacing[0] * spacing[1] * spacing[2];
    }
};

}  // namespace vdbmesh
