#include "tables/front_search.h"

#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/tables/exact_cell_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace vdbmesh::detail {

namespace {

// An unordered face and the sign of a given orientation relative to its sorted order.
struct FaceKey
{
    std::array<int, 3> sorted;
    bool operator<(const FaceKey& o) const { return sorted < o.sorted; }
};

int
orientationSign(const Triangle& t, FaceKey& key)
{
    key.sorted = t;
    std::sort(key.sorted.begin(), key.sorted.end());
    // Even rotations of the sorted triple keep the orientation.
    const bool even = (t[0] == key.sorted[0] && t[1] == key.sorted[1]) ||
        (t[1] == key.sorted[0] && t[2] == key.sorted[1]) ||
        (t[2] == key.sorted[0] && t[0] == key.sorted[1]);
    return even ? 1 : -1;
}

std::array<Triangle, 4>
outwardFaces(const Tet& t)
{
    return {{{t[0], t[2], t[1]}, {t[0], t[1], t[3]}, {t[1], t[2], t[3]}, {t[0], t[3], t[2]}}};
}

using Vec = Vec3;

Vec
sub(const Vec& a, const Vec& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec
cross(const Vec& a, const Vec& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double
dot(const Vec& a, const Vec& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Separating-axis test for two convex point sets given by their vertices, faces and edges:
// true when their interiors overlap (touching counts as disjoint).
bool
interiorsOverlap(const std::vector<Vec>& p, const std::vector<Triangle>& pFaces,
    const std::vector<std::array<int, 2>>& pEdges, const std::vector<Vec>& q,
    const std::vector<Triangle>& qFaces, const std::vector<std::array<int, 2>>& qEdges)
{
    auto separates = [&](const Vec& n) {
        const double len = std::sqrt(dot(n, n));
        if (len < 1e-12) return false;
        double pMin = 1e300, pMax = -1e300, qMin = 1e300, qMax = -1e300;
        for (const auto& v : p) {
            const double d = dot(n, v) / len;
            pMin = std::min(pMin, d);
            pMax = std::max(pMax, d);
        }
        for (const auto& v : q) {
            const double d = dot(n, v) / len;
            qMin = std::min(qMin, d);
            qMax = std::max(qMax, d);
        }
        constexpr double eps = 1e-9;
        return pMax <= qMin + eps || qMax <= pMin + eps;
    };
    auto normal = [](const std::vector<Vec>& pts, const Triangle& f) {
        return cross(sub(pts[f[1]], pts[f[0]]), sub(pts[f[2]], pts[f[0]]));
    };
    for (const auto& f : pFaces) {
        if (separates(normal(p, f))) return false;
    }
    for (const auto& f : qFaces) {
        if (separates(normal(q, f))) return false;
    }
    for (const auto& a : pEdges) {
        for (const auto& b : qEdges) {
            if (separates(cross(sub(p[a[1]], p[a[0]]), sub(q[b[1]], q[b[0]])))) return false;
        }
    }
    return true;
}

const std::vector<Triangle> kTetFaces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
const std::vector<std::array<int, 2>> kTetEdges = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
const std::vector<Triangle> kTriangleFaces = {{0, 1, 2}};
const std::vector<std::array<int, 2>> kTriangleEdges = {{0, 1}, {1, 2}, {2, 0}};

// Fixed parameter samples for pruning: the box centre and two off-centre points.
constexpr int kSampleCount = 3;

class FrontSearch
{
public:
    FrontSearch(
        unsigned caseIndex, const std::vector<int>& vertices, const std::vector<Triangle>& boundary)
        : mCase(caseIndex), mVertices(vertices), mBoundary(boundary)
    {
        for (int s = 0; s < kSampleCount; ++s) {
            double t[kCubeEdges];
            for (int e = 0; e < kCubeEdges; ++e) {
                t[e] = s == 0 ? 0.5 : 0.15 + 0.7 * std::fmod(0.618034 * (e + 1) * (s + 2), 1.0);
            }
            for (int v = 0; v < kCellVertexCount; ++v) mPos[s][v] = vertexPosition(caseIndex, v, t);
        }
        for (const auto& tri : boundary) {
            FaceKey key;
            const int sign = orientationSign(tri, key);
            mResidual[key] += sign;
            mUses[key] += 1;
        }
    }

    std::optional<std::vector<Tet>> run(int maxTets)
    {
        const int lowerBound = int((mBoundary.size() + 3) / 4);
        for (int limit = lowerBound; limit <= maxTets; ++limit) {
            mLimit = limit;
            mBudget = 200000;
            mTets.clear();
            if (dfs()) return mTets;
        }
        return std::nullopt;
    }

private:
    bool overlapsExisting(const Tet& t) const
    {
        for (int s = 0; s < kSampleCount; ++s) {
            const std::vector<Vec> p = {mPos[s][t[0]], mPos[s][t[1]], mPos[s][t[2]], mPos[s][t[3]]};
            for (const auto& other : mTets) {
                const std::vector<Vec> q = {
                    mPos[s][other[0]], mPos[s][other[1]], mPos[s][other[2]], mPos[s][other[3]]};
                if (interiorsOverlap(p, kTetFaces, kTetEdges, q, kTetFaces, kTetEdges)) {
                    return true;
                }
            }
            // A tet that a boundary triangle cuts into reaches outside the polyhedron.
            for (const auto& b : mBoundary) {
                const std::vector<Vec> q = {mPos[s][b[0]], mPos[s][b[1]], mPos[s][b[2]]};
                if (interiorsOverlap(p, kTetFaces, kTetEdges, q, kTriangleFaces, kTriangleEdges)) {
                    return true;
                }
            }
        }
        return false;
    }

    // Applies (+1) or removes (-1) a tet's faces; returns false if the residual left its
    // allowed range (a face used from the same side twice, or by three tets).
    bool apply(const Tet& t, int direction)
    {
        bool ok = true;
        for (const auto& f : outwardFaces(t)) {
            FaceKey key;
            const int sign = orientationSign(f, key);
            int& r = mResidual[key];
            int& u = mUses[key];
            r -= direction * sign;
            u += direction;
            if (r < -1 || r > 1 || u > 2) ok = false;
        }
        return ok;
    }

    bool candidateValid(const Tet& t)
    {
        if (!tetPositiveOverBox(mCase, t)) return false;
        if (!apply(t, +1)) {
            apply(t, -1);
            return false;
        }
        apply(t, -1);
        return !overlapsExisting(t);
    }

    bool dfs()
    {
        if (--mBudget < 0) return false;
        // Open faces of the front; done when none is left.
        int open = 0;
        std::vector<Tet> bestCandidates;
        bool first = true;
        for (const auto& [key, r] : mResidual) {
            if (r == 0) continue;
            ++open;
            if (!first && bestCandidates.size() <= 1) continue;
            // The open side of this face: orientation with residual +1, tets cover it from
            // the inside of that orientation.
            const Triangle g =
                r > 0 ? key.sorted : Triangle{key.sorted[0], key.sorted[2], key.sorted[1]};
            std::vector<Tet> candidates;
            for (int v : mVertices) {
                if (v == g[0] || v == g[1] || v == g[2]) continue;
                const Tet t{g[0], g[2], g[1], v};
                if (candidateValid(t)) candidates.push_back(t);
            }
            if (first || candidates.size() < bestCandidates.size()) {
                bestCandidates = std::move(candidates);
                first = false;
            }
            if (bestCandidates.empty()) return false;
        }
        if (open == 0) return true;
        if (int(mTets.size()) + (open + 3) / 4 > mLimit) return false;
        for (const auto& t : bestCandidates) {
            apply(t, +1);
            mTets.push_back(t);
            if (dfs()) return true;
            mTets.pop_back();
            apply(t, -1);
        }
        return false;
    }

    unsigned mCase;
    std::vector<int> mVertices;
    std::vector<Triangle> mBoundary;
    std::array<std::array<Vec, kCellVertexCount>, kSampleCount> mPos{};
    std::map<FaceKey, int> mResidual;
    std::map<FaceKey, int> mUses;
    std::vector<Tet> mTets;
    int mLimit = 0;
    long mBudget = 0;
};

}  // namespace

std::optional<std::vector<Tet>>
searchTetrahedralization(unsigned caseIndex, const std::vector<int>& vertices,
    const std::vector<Triangle>& boundary, int maxTets)
{
    FrontSearch search(caseIndex, vertices, boundary);
    return search.run(maxTets);
}

}  // namespace vdbmesh::detail
