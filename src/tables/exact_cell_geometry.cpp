#include "vdbmesh/tables/exact_cell_geometry.h"

#include "vdbmesh/mesher/cube.h"

namespace vdbmesh::detail {

namespace {

bool
isEdgeVertex(int v)
{
    return v >= kEdgeVertexBase && v < kEdgeVertexBase + kCubeEdges;
}

// The inside and outside corner of edge e in this case; the caller guarantees e crosses.
std::array<int, 2>
insideOutsideCorners(unsigned caseIndex, int e)
{
    const int lo = kEdgeCorners[e][0];
    const int hi = kEdgeCorners[e][1];
    return cornerInside(caseIndex, lo) ? std::array<int, 2>{lo, hi} : std::array<int, 2>{hi, lo};
}

}  // namespace

ExactPoint
exactVertexPosition(unsigned caseIndex, int v, unsigned farBits)
{
    if (v == kCentreVertex) return {kExactScale / 2, kExactScale / 2, kExactScale / 2};
    if (!isEdgeVertex(v)) {
        const auto o = cornerOffset(v);
        return {o[0] * kExactScale, o[1] * kExactScale, o[2] * kExactScale};
    }
    const int e = v - kEdgeVertexBase;
    const auto [in, out] = insideOutsideCorners(caseIndex, e);
    const std::int64_t t = ((farBits >> e) & 1u) ? kExactScale - 1 : 1;  // tau or 1 - tau
    const auto a = cornerOffset(in);
    const auto b = cornerOffset(out);
    ExactPoint p{};
    for (int i = 0; i < 3; ++i) p[i] = a[i] * kExactScale + t * (b[i] - a[i]);
    return p;
}

Vec3
vertexPosition(unsigned caseIndex, int v, const double* t)
{
    if (v == kCentreVertex) return {0.5, 0.5, 0.5};
    if (!isEdgeVertex(v)) {
        const auto o = cornerOffset(v);
        return {double(o[0]), double(o[1]), double(o[2])};
    }
    const int e = v - kEdgeVertexBase;
    const auto [in, out] = insideOutsideCorners(caseIndex, e);
    const auto a = cornerOffset(in);
    const auto b = cornerOffset(out);
    Vec3 p{};
    for (int i = 0; i < 3; ++i) p[i] = a[i] + t[e] * (b[i] - a[i]);
    return p;
}

std::int64_t
orient3dExact(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d)
{
    // Coordinates are at most 1000 in magnitude: products stay far below 2^63.
    const std::int64_t ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const std::int64_t vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const std::int64_t wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

double
orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

bool
tetPositiveOverBox(unsigned caseIndex, const std::array<int, 4>& v)
{
    // The edges whose parameters this tet depends on; the box has 2^k corners.
    int edges[4];
    int k = 0;
    for (int i = 0; i < 4; ++i) {
        if (isEdgeVertex(v[i])) edges[k++] = v[i] - kEdgeVertexBase;
    }
    for (unsigned corner = 0; corner < (1u << k); ++corner) {
        unsigned farBits = 0;
        for (int i = 0; i < k; ++i) {
            if ((corner >> i) & 1u) farBits |= 1u << edges[i];
        }
        const std::int64_t det = orient3dExact(exactVertexPosition(caseIndex, v[0], farBits),
            exactVertexPosition(caseIndex, v[1], farBits),
            exactVertexPosition(caseIndex, v[2], farBits),
            exactVertexPosition(caseIndex, v[3], farBits));
        if (det <= 0) return false;
    }
    return true;
}

bool
pyramidPositiveOverBox(unsigned caseIndex, const std::array<int, 5>& v)
{
    return tetPositiveOverBox(caseIndex, {v[0], v[1], v[2], v[4]}) &&
        tetPositiveOverBox(caseIndex, {v[0], v[2], v[3], v[4]}) &&
        tetPositiveOverBox(caseIndex, {v[0], v[1], v[3], v[4]}) &&
        tetPositiveOverBox(caseIndex, {v[1], v[2], v[3], v[4]});
}

unsigned
vertexFaceMask(int v)
{
    unsigned mask = 0;
    for (int f = 0; f < kCubeFaces; ++f) {
        const auto& fc = kFaceCorners[f];
        auto onFace = [&](int c) { return c == fc[0] || c == fc[1] || c == fc[2] || c == fc[3]; };
        if (v < kEdgeVertexBase) {
            if (onFace(v)) mask |= 1u << f;
        } else if (isEdgeVertex(v)) {
            const int e = v - kEdgeVertexBase;
            if (onFace(kEdgeCorners[e][0]) && onFace(kEdgeCorners[e][1])) mask |= 1u << f;
        }
    }
    return mask;
}

}  // namespace vdbmesh::detail
