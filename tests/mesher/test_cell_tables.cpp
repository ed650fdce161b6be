// Proof of the cut-cell tables, for every case of both modes and every edge parameter in
// [tau, 1 - tau] (docs/design.md §3 rule 5). Everything here is computed independently of the
// generator: positions, the face polygons (by angle, not by walking), the fan order and the
// inside test (winding number).
#include "vdbmesh/mesher/cell_tables.h"
#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/edge_parameter.h"
#include "vdbmesh/tables/cell_table_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace vdbmesh {
namespace {

constexpr CellTableMode kModes[2] = {CellTableMode::HEX_TET, CellTableMode::HEX_PYRAMID_TET};
const char*
modeName(CellTableMode m)
{
    return m == CellTableMode::HEX_TET ? "hex-tet" : "hex-pyramid-tet";
}

using Poly = std::vector<int>;  // an oriented face: 3 or 4 cell vertex ids

bool
isEdge(int v)
{
    return v >= kEdgeVertexBase && v < kEdgeVertexBase + kCubeEdges;
}

// ---- exact geometry, written again here so the proof does not trust the generator's -------

constexpr long kScale = 1000;  // tau = 1/1000 = kEdgeTau
static_assert(kEdgeTau == 1.0 / kScale, "the proof's box must be the runtime clamp's");

using IP = std::array<long, 3>;

// Vertex v of case c; edge e's parameter is tau or 1 - tau as bit e of farBits.
IP
exactPosition(unsigned c, int v, unsigned farBits)
{
    if (v == kCentreVertex) return {kScale / 2, kScale / 2, kScale / 2};
    if (v < kEdgeVertexBase) {
        const auto o = cornerOffset(v);
        return {o[0] * kScale, o[1] * kScale, o[2] * kScale};
    }
    const int e = v - kEdgeVertexBase;
    int in = kEdgeCorners[e][0], out = kEdgeCorners[e][1];
    if (!cornerInside(c, in)) std::swap(in, out);
    const long t = (farBits >> e) & 1u ? kScale - 1 : 1;
    const auto a = cornerOffset(in), b = cornerOffset(out);
    return {a[0] * kScale + t * (b[0] - a[0]), a[1] * kScale + t * (b[1] - a[1]),
        a[2] * kScale + t * (b[2] - a[2])};
}

long
orientExact(const IP& a, const IP& b, const IP& c, const IP& d)
{
    const long u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const long v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const long w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Positive at every corner of the box of the tet's edge parameters, hence on the whole box
// (signed volume is multilinear in them).
bool
positiveEverywhere(unsigned c, const std::array<int, 4>& t)
{
    unsigned edges = 0;
    for (int v : t) {
        if (isEdge(v)) edges |= 1u << (v - kEdgeVertexBase);
    }
    // Enumerate the subsets of `edges`: every corner of its parameter box.
    for (unsigned far = edges;; far = (far - 1) & edges) {
        if (orientExact(exactPosition(c, t[0], far), exactPosition(c, t[1], far),
                exactPosition(c, t[2], far), exactPosition(c, t[3], far)) <= 0) {
            return false;
        }
        if (far == 0) break;
    }
    return true;
}

using P3 = std::array<double, 3>;

P3
position(unsigned c, int v, const double* t)
{
    if (v == kCentreVertex) return {0.5, 0.5, 0.5};
    if (v < kEdgeVertexBase) {
        const auto o = cornerOffset(v);
        return {double(o[0]), double(o[1]), double(o[2])};
    }
    const int e = v - kEdgeVertexBase;
    int in = kEdgeCorners[e][0], out = kEdgeCorners[e][1];
    if (!cornerInside(c, in)) std::swap(in, out);
    const auto a = cornerOffset(in), b = cornerOffset(out);
    return {a[0] + t[e] * (b[0] - a[0]), a[1] + t[e] * (b[1] - a[1]), a[2] + t[e] * (b[2] - a[2])};
}

// Twice the position at midpoint parameters: integer, translation-covariant.
std::array<int, 3>
doubledPosition(int v)
{
    if (v < kEdgeVertexBase) {
        const auto o = cornerOffset(v);
        return {2 * o[0], 2 * o[1], 2 * o[2]};
    }
    const auto a = cornerOffset(kEdgeCorners[v - kEdgeVertexBase][0]);
    const auto b = cornerOffset(kEdgeCorners[v - kEdgeVertexBase][1]);
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

// The face (0-5) all vertices of p lie on, or -1.
int
commonFace(const Poly& p)
{
    for (int f = 0; f < kCubeFaces; ++f) {
        const int axis = f / 2, value = 2 * (f % 2);
        bool all = true;
        for (int v : p) all = all && v != kCentreVertex && doubledPosition(v)[axis] == value;
        if (all) return f;
    }
    return -1;
}

Poly
normalised(Poly p)
{
    std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
    return p;
}

Poly
reversedPoly(const Poly& p)
{
    return normalised(Poly(p.rbegin(), p.rend()));
}

// ---- the elements of a case, from the checked-in tables the mesher uses --------------------

struct CaseElements
{
    std::vector<std::array<int, 4>> tets;
    std::vector<std::array<int, 5>> pyramids;
    std::vector<Poly> surface;
};

CaseElements
elementsOf(CellTableMode mode, unsigned c)
{
    CaseElements out;
    const auto entry = cellCaseElements(mode, c);
    for (const auto& t : entry.tets) out.tets.push_back({t[0], t[1], t[2], t[3]});
    for (const auto& p : entry.pyramids) out.pyramids.push_back({p[0], p[1], p[2], p[3], p[4]});
    for (const auto& s : entry.surface) out.surface.push_back(normalised({s[0], s[1], s[2]}));
    return out;
}

std::vector<Poly>
outwardFaces(const CaseElements& e)
{
    std::vector<Poly> faces;
    for (const auto& t : e.tets) {
        for (Poly f : {Poly{t[0], t[2], t[1]}, Poly{t[0], t[1], t[3]}, Poly{t[1], t[2], t[3]},
                 Poly{t[0], t[3], t[2]}}) {
            faces.push_back(normalised(f));
        }
    }
    for (const auto& p : e.pyramids) {
        faces.push_back(normalised({p[0], p[3], p[2], p[1]}));
        for (int i = 0; i < 4; ++i) faces.push_back(normalised({p[i], p[(i + 1) % 4], p[4]}));
    }
    return faces;
}

// The faces left after cancelling opposite pairs; fails the test on a face used from the same
// side twice or by more than two elements.
std::vector<Poly>
residualFaces(const CaseElements& e, const std::string& where)
{
    std::map<Poly, std::vector<Poly>> bySet;
    for (const auto& f : outwardFaces(e)) {
        Poly key = f;
        std::sort(key.begin(), key.end());
        bySet[key].push_back(f);
    }
    std::vector<Poly> residual;
    for (const auto& [key, list] : bySet) {
        if (list.size() == 1) {
            residual.push_back(list[0]);
        } else {
            EXPECT_TRUE(list.size() == 2 && list[0] == reversedPoly(list[1]))
                << where << ": inner face used " << list.size() << " times or from one side";
        }
    }
    return residual;
}

// Rule 1 and 2, derived independently: the inside part of face f is the convex hull of its
// inside corners and edge nodes, ordered by angle around the face centre (counter-clockwise
// seen from outside), fanned from its first vertex in the order "corners first, then z, y, x".
std::vector<Poly>
expectedFaceElements(unsigned c, int f, bool keepFullFace)
{
    const int axis = f / 2;
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;  // right-handed in-face axes
    std::vector<int> verts;
    for (int v = 0; v < kEdgeVertexBase + kCubeEdges; ++v) {
        if (commonFace({v}) < 0) continue;
        const auto p = doubledPosition(v);
        if (p[axis] != 2 * (f % 2)) continue;
        if (v < kEdgeVertexBase ? cornerInside(c, v) : edgeCrosses(c, v - kEdgeVertexBase)) {
            verts.push_back(v);
        }
    }
    bool anyCorner = false;
    for (int v : verts) anyCorner = anyCorner || v < kEdgeVertexBase;
    if (!anyCorner) return {};
    const double sign = f % 2 ? 1.0 : -1.0;  // outward normal along axis
    std::sort(verts.begin(), verts.end(), [&](int a, int b) {
        const auto pa = doubledPosition(a), pb = doubledPosition(b);
        return std::atan2(sign * (pa[w] - 1), pa[u] - 1) <
            std::atan2(sign * (pb[w] - 1), pb[u] - 1);
    });
    const bool full =
        std::count_if(verts.begin(), verts.end(), [](int v) { return v < kEdgeVertexBase; }) == 4;
    if (keepFullFace && full) return {normalised(verts)};
    auto key = [](int v) {
        const auto p = doubledPosition(v);
        return std::make_tuple(v < kEdgeVertexBase ? 0 : 1, p[2], p[1], p[0]);
    };
    const auto first =
        std::min_element(verts.begin(), verts.end(), [&](int a, int b) { return key(a) < key(b); });
    std::rotate(verts.begin(), first, verts.end());
    std::vector<Poly> fan;
    for (std::size_t i = 1; i + 1 < verts.size(); ++i)
        fan.push_back(normalised({verts[0], verts[i], verts[i + 1]}));
    return fan;
}

std::string
caseName(CellTableMode mode, unsigned c)
{
    return std::string(modeName(mode)) + " case " + std::to_string(c);
}

// ---- the checked-in tables are the generator's output --------------------------------------

TEST(CellTables, CheckedInSourceIsTheGeneratorOutput)
{
    const auto hexTet = generateCellTable(CellTableMode::HEX_TET);
    const auto pyramid = generateCellTable(CellTableMode::HEX_PYRAMID_TET);
    const std::string path = std::string(VDBMESH_SOURCE_DIR) + "/src/mesher/cell_tables.inc";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << "cannot read " << path;
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(text.str() == renderCellTablesSource(hexTet, pyramid, kCellTablesCommand))
        << path << " is stale: run `" << kCellTablesCommand << "`";

    // And the compiled-in rows are the generated ones.
    for (const auto* table : {&hexTet, &pyramid}) {
        for (unsigned c = 0; c < 256; ++c) {
            const auto entry = cellCaseElements(table->mode, c);
            const auto& gen = table->cases[c];
            ASSERT_EQ(entry.tets.size(), gen.tets.size()) << caseName(table->mode, c);
            ASSERT_EQ(entry.pyramids.size(), gen.pyramids.size()) << caseName(table->mode, c);
            ASSERT_EQ(entry.surface.size(), gen.surface.size()) << caseName(table->mode, c);
            for (std::size_t i = 0; i < gen.tets.size(); ++i) EXPECT_EQ(entry.tets[i], gen.tets[i]);
            for (std::size_t i = 0; i < gen.pyramids.size(); ++i)
                EXPECT_EQ(entry.pyramids[i], gen.pyramids[i]);
            for (std::size_t i = 0; i < gen.surface.size(); ++i)
                EXPECT_EQ(entry.surface[i], gen.surface[i]);
        }
    }
}

TEST(CellTables, SizesAreReported)
{
    const auto hexTet = generateCellTable(CellTableMode::HEX_TET);
    const auto pyramid = generateCellTable(CellTableMode::HEX_PYRAMID_TET);
    std::cout << "hex-tet: " << hexTet.totalTets << " tets, max " << hexTet.maxElementsPerCase
              << " per case; hex-pyramid-tet: " << pyramid.totalTets << " tets + "
              << pyramid.totalPyramids << " pyramids, max " << pyramid.maxElementsPerCase << "\n";
    EXPECT_TRUE(hexTet.cases[0].tets.empty() && hexTet.cases[255].tets.empty());
    for (unsigned c = 1; c < 255; ++c) {
        EXPECT_FALSE(hexTet.cases[c].tets.empty()) << c;
        EXPECT_TRUE(hexTet.cases[c].pyramids.empty()) << c;
    }
}

// ---- (a) every element positive for every cut position -------------------------------------

TEST(CellTables, EveryElementIsPositiveOverTheWholeParameterBox)
{
    for (auto mode : kModes) {
        for (unsigned c = 1; c < 255; ++c) {
            const auto e = elementsOf(mode, c);
            for (const auto& t : e.tets) {
                EXPECT_TRUE(positiveEverywhere(c, t)) << caseName(mode, c) << " tet " << t[0] << ","
                                                      << t[1] << "," << t[2] << "," << t[3];
                EXPECT_TRUE(mode == CellTableMode::HEX_PYRAMID_TET ||
                    std::find(t.begin(), t.end(), kCentreVertex) == t.end())
                    << caseName(mode, c) << ": hex-tet must be Steiner-free";
            }
            for (const auto& p : e.pyramids) {
                // Apex strictly above the (planar, convex) base: both diagonal splits positive.
                EXPECT_TRUE(positiveEverywhere(c, {p[0], p[1], p[2], p[4]}) &&
                    positiveEverywhere(c, {p[0], p[2], p[3], p[4]}) &&
                    positiveEverywhere(c, {p[0], p[1], p[3], p[4]}) &&
                    positiveEverywhere(c, {p[1], p[2], p[3], p[4]}))
                    << caseName(mode, c) << " pyramid with apex " << p[4];
                EXPECT_TRUE(commonFace({p[0], p[1], p[2], p[3]}) >= 0 && p[0] < 8 && p[1] < 8 &&
                    p[2] < 8 && p[3] < 8)
                    << caseName(mode, c) << ": a pyramid base must be a full cube face";
                EXPECT_LT(commonFace({p[0], p[1], p[2], p[3], p[4]}), 0)
                    << caseName(mode, c) << ": apex on its base's face";
            }
        }
    }
}

// ---- (b) faces match: the boundary is exactly the face fans and the surface ----------------

TEST(CellTables, FacesMatchAndTheBoundaryIsFacePolygonsPlusSurface)
{
    for (auto mode : kModes) {
        const bool keepFull = mode == CellTableMode::HEX_PYRAMID_TET;
        for (unsigned c = 1; c < 255; ++c) {
            const auto name = caseName(mode, c);
            const auto e = elementsOf(mode, c);
            const auto residual = residualFaces(e, name);

            std::map<int, std::set<Poly>> onFace;
            std::set<Poly> offFace;
            for (const auto& f : residual) {
                const int face = commonFace(f);
                if (face >= 0) {
                    onFace[face].insert(f);
                } else {
                    offFace.insert(f);
                }
            }
            for (int f = 0; f < kCubeFaces; ++f) {
                const auto expected = expectedFaceElements(c, f, keepFull);
                EXPECT_EQ(onFace[f], std::set<Poly>(expected.begin(), expected.end()))
                    << name << " face " << f << " is not covered exactly once by its fan";
            }
            // Off the cube faces: exactly the listed surface triangles, all of edge nodes,
            // touching every crossing edge.
            EXPECT_EQ(offFace, std::set<Poly>(e.surface.begin(), e.surface.end())) << name;
            std::set<int> surfaceNodes;
            for (const auto& s : e.surface) {
                for (int v : s) {
                    EXPECT_TRUE(isEdge(v)) << name << ": surface vertex " << v;
                    surfaceNodes.insert(v);
                }
            }
            for (int edge = 0; edge < kCubeEdges; ++edge) {
                EXPECT_EQ(surfaceNodes.count(kEdgeVertexBase + edge) == 1, edgeCrosses(c, edge))
                    << name << " edge " << edge;
            }
            // The boundary is closed: every directed edge once, and its reverse once.
            std::map<std::pair<int, int>, int> directed;
            for (const auto& f : residual) {
                for (std::size_t i = 0; i < f.size(); ++i)
                    directed[{f[i], f[(i + 1) % f.size()]}]++;
            }
            for (const auto& [d, n] : directed) {
                EXPECT_EQ(n, 1) << name;
                EXPECT_EQ(directed.count({d.second, d.first}), 1u) << name << ": open boundary";
            }
        }
    }
}

// ---- (c) no overlap: points lie in as many elements as the boundary winds around them -------

double
solidAngle(const P3& p, const P3& a, const P3& b, const P3& c)
{
    const P3 x{a[0] - p[0], a[1] - p[1], a[2] - p[2]};
    const P3 y{b[0] - p[0], b[1] - p[1], b[2] - p[2]};
    const P3 z{c[0] - p[0], c[1] - p[1], c[2] - p[2]};
    auto dot = [](const P3& u, const P3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
    auto len = [&](const P3& u) { return std::sqrt(dot(u, u)); };
    const double det = x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) +
        x[2] * (y[0] * z[1] - y[1] * z[0]);
    const double lx = len(x), ly = len(y), lz = len(z);
    const double den = lx * ly * lz + dot(x, y) * lz + dot(y, z) * lx + dot(z, x) * ly;
    return 2.0 * std::atan2(det, den);
}

double
orient(const P3& a, const P3& b, const P3& c, const P3& d)
{
    const P3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const P3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const P3 w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// 1 inside, 0 outside, -1 too close to a face to tell.
int
inTet(const P3& p, const P3& a, const P3& b, const P3& c, const P3& d)
{
    const double o[4] = {
        orient(p, b, c, d), orient(a, p, c, d), orient(a, b, p, d), orient(a, b, c, p)};
    bool in = true;
    for (double x : o) {
        if (std::abs(x) < 1e-12) return -1;
        in = in && x > 0;
    }
    return in ? 1 : 0;
}

TEST(CellTables, ElementsTileTheInsideWithoutOverlap)
{
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> param(kEdgeTau, 1.0 - kEdgeTau), unit(0.0, 1.0);
    for (auto mode : kModes) {
        for (unsigned c = 1; c < 255; ++c) {
            const auto name = caseName(mode, c);
            const auto e = elementsOf(mode, c);
            const auto residual = residualFaces(e, name);
            // Pyramids split on one base diagonal: the union is exactly the pyramid.
            std::vector<std::array<int, 4>> tets = e.tets;
            for (const auto& p : e.pyramids) {
                tets.push_back({p[0], p[1], p[2], p[4]});
                tets.push_back({p[0], p[2], p[3], p[4]});
            }
            for (int s = 0; s < 24; ++s) {
                double t[kCubeEdges];
                for (double& x : t) x = s == 0 ? kEdgeTau : s == 1 ? 1 - kEdgeTau : param(rng);
                auto count = [&](const P3& p) {
                    int n = 0;
                    for (const auto& tt : tets) {
                        const int in = inTet(p, position(c, tt[0], t), position(c, tt[1], t),
                            position(c, tt[2], t), position(c, tt[3], t));
                        if (in < 0) return -1;
                        n += in;
                    }
                    return n;
                };
                // Next to every corner, closer than any edge node: inside iff the corner is.
                for (int corner = 0; corner < 8; ++corner) {
                    const auto o = cornerOffset(corner);
                    const P3 p{o[0] ? 1 - 2.1e-4 : 2.1e-4, o[1] ? 1 - 3.7e-4 : 3.7e-4,
                        o[2] ? 1 - 1.3e-4 : 1.3e-4};
                    EXPECT_EQ(count(p), cornerInside(c, corner) ? 1 : 0)
                        << name << " corner " << corner;
                }
                for (int q = 0; q < 60; ++q) {
                    const P3 p{unit(rng), unit(rng), unit(rng)};
                    const int n = count(p);
                    if (n < 0) continue;
                    double winding = 0;
                    for (const auto& f : residual) {
                        for (std::size_t i = 1; i + 1 < f.size(); ++i) {
                            winding += solidAngle(p, position(c, f[0], t), position(c, f[i], t),
                                position(c, f[i + 1], t));
                        }
                    }
                    winding /= 4.0 * M_PI;
                    ASSERT_NEAR(winding, std::round(winding), 1e-6) << name;
                    EXPECT_TRUE(std::round(winding) == 0 || std::round(winding) == 1) << name;
                    EXPECT_EQ(n, int(std::round(winding)))
                        << name << ": point in " << n << " elements";
                }
            }
        }
    }
}

// ---- (d) the split of a face depends only on that face ------------------------------------

// The elements' faces on cube face f as sets of translation-covariant positions.
std::set<std::vector<std::array<int, 3>>>
faceSplit(CellTableMode mode, unsigned c, int f, std::array<int, 3> shift)
{
    std::set<std::vector<std::array<int, 3>>> out;
    const auto e = elementsOf(mode, c);
    for (const auto& poly : outwardFaces(e)) {
        if (commonFace(poly) != f) continue;
        std::vector<std::array<int, 3>> pts;
        for (int v : poly) {
            auto p = doubledPosition(v);
            for (int i = 0; i < 3; ++i) p[i] += shift[i];
            pts.push_back(p);
        }
        std::sort(pts.begin(), pts.end());
        out.insert(pts);
    }
    return out;
}

TEST(CellTables, FaceSplitDependsOnlyOnTheFace)
{
    for (auto mode : kModes) {
        for (int axis = 0; axis < 3; ++axis) {
            std::array<int, 3> shift{0, 0, 0};
            shift[axis] = 2;  // the upper cell, one cell along the axis, in doubled units
            for (unsigned lower = 1; lower < 256; ++lower) {
                for (unsigned upper = 1; upper < 256; ++upper) {
                    // Only pairs that agree on the shared face's four corners can be neighbours.
                    bool agree = true;
                    for (int c = 0; c < 8; ++c) {
                        if (cornerOffset(c)[axis] == 1) {
                            agree = agree &&
                                cornerInside(lower, c) == cornerInside(upper, c ^ (1 << axis));
                        }
                    }
                    if (!agree || lower == 255 || upper == 255) continue;
                    EXPECT_EQ(faceSplit(mode, lower, 2 * axis + 1, {0, 0, 0}),
                        faceSplit(mode, upper, 2 * axis, shift))
                        << modeName(mode) << " axis " << axis << " cases " << lower << " | "
                        << upper;
                }
            }
        }
    }
}

TEST(CellTables, FullFacesOfHexTetCellsUseTheKuhnDiagonal)
{
    for (unsigned c = 1; c < 255; ++c) {
        for (int f = 0; f < kCubeFaces; ++f) {
            const auto& fc = kFaceCorners[f];
            if (!(cornerInside(c, fc[0]) && cornerInside(c, fc[1]) && cornerInside(c, fc[2]) &&
                    cornerInside(c, fc[3])))
                continue;
            const int lowest = *std::min_element(fc.begin(), fc.end());
            const int highest = *std::max_element(fc.begin(), fc.end());
            for (const auto& tri : expectedFaceElements(c, f, false)) {
                EXPECT_TRUE(std::count(tri.begin(), tri.end(), lowest) &&
                    std::count(tri.begin(), tri.end(), highest))
                    << "case " << c << " face " << f;
            }
            // Kuhn tets of a full cell cut this face on the same diagonal.
            for (const auto& k : kKuhnTets) {
                Poly onFace;
                for (int v : k)
                    if (std::count(fc.begin(), fc.end(), v)) onFace.push_back(v);
                if (onFace.size() == 3) {
                    EXPECT_TRUE(std::count(onFace.begin(), onFace.end(), lowest) &&
                        std::count(onFace.begin(), onFace.end(), highest));
                }
            }
        }
    }
}

}  // namespace
}  // namespace vdbmesh
