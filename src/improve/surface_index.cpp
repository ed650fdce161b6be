#include "improve/surface_index.h"

#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/mesher/lattice_edge.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vdbmesh::detail {

namespace {

using P = std::array<double, 3>;

P
sub(const P& a, const P& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
P
cross(const P& a, const P& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double
dot(const P& a, const P& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double
norm(const P& a)
{
    return std::sqrt(dot(a, a));
}
double
orient(const P& a, const P& b, const P& c, const P& d)
{
    return dot(cross(sub(b, a), sub(c, a)), sub(d, a));
}

// Relative tolerance of the orientation tests: far above rounding (1e-16), far below any
// element this mesher makes (kMinWarpedJacobian).
constexpr double kTolerance = 1e-10;

// 2D (the plane's two axes other than `drop`) tests, for coplanar pieces.
struct Flat
{
    int drop;
    double x(const P& p) const { return p[drop == 0 ? 1 : 0]; }
    double y(const P& p) const { return p[drop == 2 ? 1 : 2]; }
    double side(const P& a, const P& b, const P& c) const
    {
        return (x(b) - x(a)) * (y(c) - y(a)) - (y(b) - y(a)) * (x(c) - x(a));
    }
};

bool
flatSegmentsMeet(const Flat& f, const P& p, const P& q, const P& a, const P& b, double tol)
{
    const double d1 = f.side(a, b, p), d2 = f.side(a, b, q), d3 = f.side(p, q, a),
                 d4 = f.side(p, q, b);
    if ((d1 > tol && d2 > tol) || (d1 < -tol && d2 < -tol) || (d3 > tol && d4 > tol) ||
        (d3 < -tol && d4 < -tol))
        return false;
    if (std::abs(d1) <= tol && std::abs(d2) <= tol && std::abs(d3) <= tol && std::abs(d4) <= tol) {
        // Collinear: they meet only where their extents along the line overlap.
        const bool alongX = std::abs(f.x(b) - f.x(a)) + std::abs(f.x(q) - f.x(p)) >=
            std::abs(f.y(b) - f.y(a)) + std::abs(f.y(q) - f.y(p));
        auto c = [&](const P& v) { return alongX ? f.x(v) : f.y(v); };
        return std::max(std::min(c(p), c(q)), std::min(c(a), c(b))) <=
            std::min(std::max(c(p), c(q)), std::max(c(a), c(b)));
    }
    return true;
}

bool
flatInside(const Flat& f, const P& p, const P& a, const P& b, const P& c, double tol)
{
    const double s = f.side(a, b, c) >= 0 ? 1.0 : -1.0;
    return s * f.side(a, b, p) >= -tol && s * f.side(b, c, p) >= -tol &&
        s * f.side(c, a, p) >= -tol;
}

// Whether segment pq meets triangle abc (touching counts).
bool
segmentMeetsTriangle(const P& p, const P& q, const P& a, const P& b, const P& c)
{
    const P n = cross(sub(b, a), sub(c, a));
    const double scale = norm(n) * norm(sub(q, p));
    const double tol = kTolerance * scale;
    const double dp = dot(n, sub(p, a)), dq = dot(n, sub(q, a));
    if ((dp > tol && dq > tol) || (dp < -tol && dq < -tol)) return false;
    if (std::abs(dp) <= tol && std::abs(dq) <= tol) {
        const int drop = std::abs(n[0]) >= std::abs(n[1]) && std::abs(n[0]) >= std::abs(n[2]) ? 0
            : std::abs(n[1]) >= std::abs(n[2])                                                ? 1
                                                                                              : 2;
        const Flat f{drop};
        const double t2 = kTolerance * norm(n);
        return flatInside(f, p, a, b, c, t2) || flatInside(f, q, a, b, c, t2) ||
            flatSegmentsMeet(f, p, q, a, b, t2) || flatSegmentsMeet(f, p, q, b, c, t2) ||
            flatSegmentsMeet(f, p, q, c, a, t2);
    }
    const double t = dp / (dp - dq);
    const P x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
    const double t3 = kTolerance * dot(n, n);
    return dot(n, cross(sub(b, a), sub(x, a))) >= -t3 &&
        dot(n, cross(sub(c, b), sub(x, b))) >= -t3 && dot(n, cross(sub(a, c), sub(x, c))) >= -t3;
}

}  // namespace

namespace {

template<typename At>
bool
meet(const SurfaceTriangle& a, const SurfaceTriangle& b, const At& at)
{
    int shared = 0;
    for (std::uint32_t u : a) shared += std::count(b.begin(), b.end(), u) > 0;
    if (shared == 3) return true;
    auto edgesMeet = [&](const SurfaceTriangle& s, const SurfaceTriangle& t) {
        // Edges of s that avoid t's vertices, against t.
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t u = s[i], v = s[(i + 1) % 3];
            if (std::count(t.begin(), t.end(), u) || std::count(t.begin(), t.end(), v)) continue;
            if (segmentMeetsTriangle(at(u), at(v), at(t[0]), at(t[1]), at(t[2]))) return true;
        }
        return false;
    };
    if (shared == 2) {
        // They share an edge: they meet elsewhere only when folded flat onto each other.
        std::uint32_t u = 0, v = 0, p = 0, q = 0;
        int k = 0;
        for (std::uint32_t w : a) {
            if (std::count(b.begin(), b.end(), w))
                (k++ == 0 ? u : v) = w;
            else
                p = w;
        }
        for (std::uint32_t w : b) {
            if (w != u && w != v) q = w;
        }
        const P U = at(u), V = at(v), A = at(p), B = at(q);
        const P e = sub(V, U);
        const double scale = dot(e, e) * std::max(norm(sub(A, U)), norm(sub(B, U)));
        if (std::abs(orient(U, V, A, B)) > kTolerance * scale) return false;
        return dot(cross(e, sub(A, U)), cross(e, sub(B, U))) > 0;  // same side of the shared edge
    }
    return edgesMeet(a, b) || edgesMeet(b, a);
}

// A triangle's box in world space, padded a little: only triangles whose boxes overlap can meet.
struct Box
{
    P lo, hi;
};

template<typename At>
Box
boxOf(const SurfaceTriangle& t, const At& at)
{
    Box b{at(t[0]), at(t[0])};
    for (int i = 1; i < 3; ++i) {
        const P p = at(t[std::size_t(i)]);
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = std::min(b.lo[a], p[a]);
            b.hi[a] = std::max(b.hi[a], p[a]);
        }
    }
    for (int a = 0; a < 3; ++a) {
        const double pad = 1e-9 * (1.0 + std::abs(b.lo[a]) + std::abs(b.hi[a]));
        b.lo[a] -= pad;
        b.hi[a] += pad;
    }
    return b;
}

bool
overlap(const Box& x, const Box& y)
{
    for (int a = 0; a < 3; ++a) {
        if (x.hi[a] < y.lo[a] || y.hi[a] < x.lo[a]) return false;
    }
    return true;
}

// The faces of one tet whose nodes are all edge nodes.
std::vector<SurfaceTriangle>
boundaryTriangles(const VolumeMesh& mesh)
{
    std::vector<SurfaceTriangle> triangles;
    for (const ElementFace& f : boundaryFaces(mesh)) {
        std::array<std::uint32_t, 4> c;
        if (faceCorners(mesh, f.element, f.face, c) == 3) triangles.push_back({c[0], c[1], c[2]});
    }
    return triangles;
}

// Whether two triangles of `fan` meet.
template<typename At>
bool
fanMeetsItself(const std::vector<SurfaceTriangle>& fan, const At& at)
{
    for (std::size_t i = 0; i < fan.size(); ++i) {
        for (std::size_t j = i + 1; j < fan.size(); ++j) {
            if (meet(fan[i], fan[j], at)) return true;
        }
    }
    return false;
}

}  // namespace

bool
trianglesMeet(
    const SurfaceTriangle& a, const SurfaceTriangle& b, const std::function<P(std::uint32_t)>& at)
{
    return meet(a, b, at);
}

SurfaceIndex::SurfaceIndex(const VolumeMesh& mesh, const ScanGeometry& geometry)
    : mMesh(mesh), mGeometry(geometry)
{
    for (const SurfaceTriangle& t : boundaryTriangles(mesh)) add(t);
}

std::array<double, 3>
SurfaceIndex::position(std::uint32_t v) const
{
    return {mMesh.nodes[3 * v], mMesh.nodes[3 * v + 1], mMesh.nodes[3 * v + 2]};
}

template<typename At, typename Fn>
void
SurfaceIndex::forEachCell(const SurfaceTriangle& t, const At& at, Fn&& fn) const
{
    std::array<std::int64_t, 3> lo{}, hi{};
    for (int i = 0; i < 3; ++i) {
        const auto q = mGeometry.worldToIndex(at(t[std::size_t(i)]));
        for (int a = 0; a < 3; ++a) {
            // A point on a cell face belongs to both cells: widen by a little.
            const std::int64_t l = std::int64_t(std::floor(q[a] - 1e-6)),
                               h = std::int64_t(std::floor(q[a] + 1e-6));
            lo[a] = i == 0 ? l : std::min(lo[a], l);
            hi[a] = i == 0 ? h : std::max(hi[a], h);
        }
    }
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
            for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
                fn(latticePointKey(x, y, z));  // a cell by its lowest corner
}

void
SurfaceIndex::add(const SurfaceTriangle& t)
{
    const std::uint32_t id = std::uint32_t(mTriangles.size());
    mTriangles.push_back(t);
    forEachCell(
        t, [this](std::uint32_t v) { return position(v); },
        [&](std::uint64_t key) { mCells[key].push_back(id); });
}

bool
SurfaceIndex::crosses(const std::vector<SurfaceTriangle>& fan,
    const std::function<bool(const SurfaceTriangle&)>& stale, Marks& marks,
    const MovedNode* moved) const
{
    const auto at = [this, moved](std::uint32_t v) {
        return moved && v == moved->node ? moved->to : position(v);
    };
    if (fanMeetsItself(fan, at)) return true;
    std::vector<Box> fanBoxes;
    for (const auto& t : fan) fanBoxes.push_back(boxOf(t, at));
    if (++marks.query == 0) {  // wrapped: start the marks again
        std::fill(marks.seen.begin(), marks.seen.end(), 0);
        marks.query = 1;
    }
    if (marks.seen.size() < mTriangles.size()) marks.seen.resize(mTriangles.size(), 0);
    bool found = false;
    for (const auto& t : fan) {
        forEachCell(t, at, [&](std::uint64_t key) {
            const auto it = mCells.find(key);
            if (found || it == mCells.end()) return;
            for (std::uint32_t id : it->second) {
                if (marks.seen[id] == marks.query) continue;
                marks.seen[id] = marks.query;
                const SurfaceTriangle& other = mTriangles[id];
                if (stale(other)) continue;
                const Box box = boxOf(other, at);
                for (std::size_t f = 0; f < fan.size() && !found; ++f) {
                    found = overlap(box, fanBoxes[f]) && meet(fan[f], other, at);
                }
                if (found) return;
            }
        });
        if (found) return true;
    }
    return false;
}

LeashedSurfaceIndex::LeashedSurfaceIndex(
    const VolumeMesh& mesh, const ScanGeometry& geometry, double drift)
    : mMesh(mesh), mGeometry(geometry), mDrift(drift + 1e-6)  // as forEachCell widens
{
    std::vector<SurfaceTriangle> triangles = boundaryTriangles(mesh);
    const auto at = [&](std::uint32_t v) {
        return P{mesh.nodes[3 * std::size_t(v)], mesh.nodes[3 * std::size_t(v) + 1],
            mesh.nodes[3 * std::size_t(v) + 2]};
    };
    std::vector<std::uint64_t> keys(triangles.size());
    using Extent = std::array<double, 3>;
    mExtent = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, triangles.size()), Extent{0, 0, 0},
        [&](const tbb::blocked_range<std::size_t>& r, Extent widest) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                P lo{}, hi{};
                for (int k = 0; k < 3; ++k) {
                    const auto q = mGeometry.worldToIndex(at(triangles[i][std::size_t(k)]));
                    for (int a = 0; a < 3; ++a) {
                        lo[a] = k == 0 ? q[a] : std::min(lo[a], q[a]);
                        hi[a] = k == 0 ? q[a] : std::max(hi[a], q[a]);
                    }
                }
                keys[i] = latticePointKey(std::int64_t(std::floor(lo[0])),
                    std::int64_t(std::floor(lo[1])), std::int64_t(std::floor(lo[2])));
                for (int a = 0; a < 3; ++a) widest[a] = std::max(widest[a], hi[a] - lo[a]);
            }
            return widest;
        },
        [](Extent a, const Extent& b) {
            for (int i = 0; i < 3; ++i) a[i] = std::max(a[i], b[i]);
            return a;
        });
    std::vector<std::uint32_t> order(triangles.size());
    std::iota(order.begin(), order.end(), 0u);
    tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
    });
    mCellKeys.resize(order.size());
    mTriangles.resize(order.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size()),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                mCellKeys[i] = keys[order[i]];
                mTriangles[i] = triangles[order[i]];
            }
        });
}

bool
LeashedSurfaceIndex::crosses(const std::vector<SurfaceTriangle>& fan,
    const std::function<bool(const SurfaceTriangle&)>& stale,
    const SurfaceIndex::MovedNode* moved) const
{
    const auto at = [this, moved](std::uint32_t v) {
        return moved && v == moved->node
            ? moved->to
            : P{mMesh.nodes[3 * std::size_t(v)], mMesh.nodes[3 * std::size_t(v) + 1],
                  mMesh.nodes[3 * std::size_t(v) + 2]};
    };
    if (fan.empty()) return false;
    if (fanMeetsItself(fan, at)) return true;
    std::vector<Box> fanBoxes;
    P lo{}, hi{};  // the fan in index space
    for (std::size_t f = 0; f < fan.size(); ++f) {
        fanBoxes.push_back(boxOf(fan[f], at));
        for (int k = 0; k < 3; ++k) {
            const auto q = mGeometry.worldToIndex(at(fan[f][std::size_t(k)]));
            for (int a = 0; a < 3; ++a) {
                lo[a] = f == 0 && k == 0 ? q[a] : std::min(lo[a], q[a]);
                hi[a] = f == 0 && k == 0 ? q[a] : std::max(hi[a], q[a]);
            }
        }
    }
    // A triangle meeting the fan has a point in the fan's box; all of it lies within mDrift of
    // where it was indexed, so its lowest cell then was at most mDrift + mExtent below the
    // fan's box and mDrift above it.
    std::array<std::int64_t, 3> first{}, last{};
    for (int a = 0; a < 3; ++a) {
        first[a] = std::int64_t(std::floor(lo[a] - mDrift - mExtent[a]));
        last[a] = std::int64_t(std::floor(hi[a] + mDrift));
    }
    for (std::int64_t z = first[2]; z <= last[2]; ++z) {
        for (std::int64_t y = first[1]; y <= last[1]; ++y) {
            // The cells of one row of x are consecutive keys.
            auto it = std::lower_bound(
                mCellKeys.begin(), mCellKeys.end(), latticePointKey(first[0], y, z));
            const std::uint64_t end = latticePointKey(last[0], y, z);
            for (; it != mCellKeys.end() && *it <= end; ++it) {
                const SurfaceTriangle& other = mTriangles[std::size_t(it - mCellKeys.begin())];
                if (stale(other)) continue;
                const Box box = boxOf(other, at);
                for (std::size_t f = 0; f < fan.size(); ++f) {
                    if (overlap(box, fanBoxes[f]) && meet(fan[f], other, at)) return true;
                }
            }
        }
    }
    return false;
}

}  // namespace vdbmesh::detail
