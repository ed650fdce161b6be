/// @file lattice_edge.h
/// @brief Which lattice edge a surface (edge) node lies on, found from its world position.
///
/// An edge node sits on the edge between two neighbouring voxels, at a fraction in
/// [kEdgeTau, 1 - kEdgeTau] of it: two of its index coordinates are integers, the third is not.
/// The warp (corner_warp.h) and the SDF sweep (sdf_sweep.h) use this to pair nodes with
/// lattice points and edges without the mesher having to keep them.
#pragma once

#include "vdbmesh/read/scan_geometry.h"

#include <array>
#include <cmath>
#include <cstdint>

namespace vdbmesh {

/// @brief A lattice point packed into 63 bits (21 per axis, offset so negative indices sort
/// in order too); scans have fewer than 2^20 voxels along an axis.
inline std::uint64_t
latticePointKey(std::int64_t x, std::int64_t y, std::int64_t z)
{
    constexpr std::int64_t kOffset = std::int64_t(1) << 20;
    return (std::uint64_t(z + kOffset) << 42) | (std::uint64_t(y + kOffset) << 21) |
        std::uint64_t(x + kOffset);
}

/// @brief The lattice point of a latticePointKey().
inline std::array<std::int64_t, 3>
latticePointOfKey(std::uint64_t key)
{
    constexpr std::int64_t kOffset = std::int64_t(1) << 20;
    constexpr std::uint64_t kMask = (std::uint64_t(1) << 21) - 1;
    return {std::int64_t(key & kMask) - kOffset, std::int64_t((key >> 21) & kMask) - kOffset,
        std::int64_t((key >> 42) & kMask) - kOffset};
}

struct LatticeEdge
{
    std::array<std::int64_t, 3> lower{};  ///< the edge's lower end (index space)
    int axis = 0;                         ///< the edge runs from lower to lower + unit(axis)
    double fraction = 0.0;                ///< where the node is, from the lower end

    std::uint64_t lowerKey() const { return latticePointKey(lower[0], lower[1], lower[2]); }
    std::uint64_t upperKey() const
    {
        auto u = lower;
        ++u[std::size_t(axis)];
        return latticePointKey(u[0], u[1], u[2]);
    }
    /// A key unique to the edge (its lower end and axis).
    std::uint64_t key() const { return lowerKey() * 3 + std::uint64_t(axis); }
};

/// @brief The lattice edge of the edge node at world point `p`: the axis whose index
/// coordinate is farthest from an integer.
inline LatticeEdge
latticeEdgeOf(const ScanGeometry& geometry, const std::array<double, 3>& p)
{
    const auto q = geometry.worldToIndex(p);
    LatticeEdge e;
    for (int i = 1; i < 3; ++i) {
        if (std::abs(q[i] - std::round(q[i])) > std::abs(q[e.axis] - std::round(q[e.axis])))
            e.axis = i;
    }
    for (int i = 0; i < 3; ++i) e.lower[std::size_t(i)] = std::llround(q[i]);
    e.lower[std::size_t(e.axis)] = std::int64_t(std::floor(q[e.axis]));
    e.fraction = q[e.axis] - double(e.lower[std::size_t(e.axis)]);
    return e;
}

/// @brief The lattice point nearest to world point `p` (a corner node's own point).
inline std::uint64_t
latticePointKeyOf(const ScanGeometry& geometry, const std::array<double, 3>& p)
{
    const auto q = geometry.worldToIndex(p);
    return latticePointKey(std::llround(q[0]), std::llround(q[1]), std::llround(q[2]));
}

}  // namespace vdbmesh
