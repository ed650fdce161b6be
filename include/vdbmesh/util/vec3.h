/// @file vec3.h
/// @brief The one 3-vector type of vdbmesh (points and directions, in mm or index units), and
/// the few operations the improvement, FE and quality code need on it.
#pragma once

#include <array>
#include <cmath>

namespace vdbmesh {

using Vec3 = std::array<double, 3>;

}  // namespace vdbmesh

namespace vdbmesh::detail {

inline Vec3
sub(const Vec3& a, const Vec3& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline double
dot(const Vec3& a, const Vec3& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3
cross(const Vec3& a, const Vec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// @brief Six times the signed volume of tet (a, b, c, d): (b - a) . ((c - a) x (d - a)),
/// expanded in this one order so every caller gets the same bits.
inline double
sixTetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
}

inline double
norm(const Vec3& a)
{
    return std::sqrt(dot(a, a));
}

}  // namespace vdbmesh::detail
