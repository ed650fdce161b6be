/// @file edge_parameter.h
/// @brief Where an edge node sits on its cube edge: linear interpolation blended by the SDF.
#pragma once

#include <algorithm>

namespace vdbmesh {

/// @brief Smallest distance of an edge node from either end of its edge, as a fraction of the
/// edge. A voxel equal to the isovalue gives t = 0; without this clamp the edge node would
/// coincide with the corner and its tetrahedra would be flat. The element tables are proven
/// positive for every parameter in [kEdgeTau, 1 - kEdgeTau] (tests/mesher/test_cell_tables.cpp).
constexpr double kEdgeTau = 1e-3;

/// @brief Parameter of the edge node measured from the inside corner, in [kEdgeTau, 1-kEdgeTau].
/// @param insideValue  field value at the inside corner (>= iso)
/// @param outsideValue field value at the outside corner (< iso)
/// @param iso          isovalue
/// @param sdf          smooth-distortion factor in [0,1]: 0 midpoint, 1 linear interpolation
/// @note t = (f(a) - iso) / (f(a) - f(b)), t' = 0.5 + sdf (t - 0.5), clamped (docs/design.md §2).
inline double
edgeParameter(double insideValue, double outsideValue, double iso, double sdf)
{
    const double t = (insideValue - iso) / (insideValue - outsideValue);
    const double blended = 0.5 + sdf * (t - 0.5);
    return std::clamp(blended, kEdgeTau, 1.0 - kEdgeTau);
}

}  // namespace vdbmesh
