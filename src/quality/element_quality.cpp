#include "vdbmesh/quality/element_quality.h"

#include "vdbmesh/util/vec3.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vdbmesh {

namespace {

constexpr double kDeg = 180.0 / M_PI;

using detail::cross;
using detail::dot;
using detail::norm;
using detail::sub;

double
det(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return dot(a, cross(b, c));
}

// Angles are compared by their cosines and turned into degrees once per element: acos is
// decreasing, so the smallest angle is acos of the largest cosine, and an element needs four
// acos calls instead of one per angle (this pass runs after every mesh).
struct AngleCosines
{
    double faceMax = -1, faceMin = 1, dihedralMax = -1, dihedralMin = 1;
    bool anyFace = false, anyDihedral = false;

    void face(double c)
    {
        faceMax = std::max(faceMax, c);
        faceMin = std::min(faceMin, c);
        anyFace = true;
    }
    void dihedral(double c)
    {
        dihedralMax = std::max(dihedralMax, c);
        dihedralMin = std::min(dihedralMin, c);
        anyDihedral = true;
    }
    void store(ElementQuality& q) const
    {
        if (anyFace) {
            q.minFaceAngle = std::min(q.minFaceAngle, std::acos(faceMax) * kDeg);
            q.maxFaceAngle = std::max(q.maxFaceAngle, std::acos(faceMin) * kDeg);
        }
        if (anyDihedral) {
            q.minDihedral = std::min(q.minDihedral, std::acos(dihedralMax) * kDeg);
            q.maxDihedral = std::max(q.maxDihedral, std::acos(dihedralMin) * kDeg);
        }
    }
};

// Cosine of the angle at vertex `at` between the directions to p and q (1, an angle of 0, if
// an edge is degenerate).
double
cosineAt(const Vec3& at, const Vec3& p, const Vec3& q)
{
    const Vec3 u = sub(p, at), v = sub(q, at);
    const double nu = norm(u), nv = norm(v);
    if (!(nu > 0 && nv > 0)) return 1;
    return std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0);
}

// Cosine of the dihedral angle along edge (a, b) between the faces through p and through q:
// the angle between p - a and q - a, both projected perpendicular to the edge.
double
dihedralCosine(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q)
{
    const Vec3 e = sub(b, a);
    const double ee = dot(e, e);
    if (!(ee > 0)) return 1;
    Vec3 u = sub(p, a), v = sub(q, a);
    const double fu = dot(u, e) / ee, fv = dot(v, e) / ee;
    for (int k = 0; k < 3; ++k) {
        u[k] -= fu * e[k];
        v[k] -= fv * e[k];
    }
    const double nu = norm(u), nv = norm(v);
    if (!(nu > 0 && nv > 0)) return 1;
    return std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0);
}

// det / product of lengths; 0 if an edge is degenerate.
double
cornerJacobian(const Vec3& e1, const Vec3& e2, const Vec3& e3)
{
    const double l = norm(e1) * norm(e2) * norm(e3);
    return l > 0 ? det(e1, e2, e3) / l : 0.0;
}

template<std::size_t N>
void
faceAngles(AngleCosines& a, const std::array<Vec3, N>& polygon)
{
    for (std::size_t i = 0; i < N; ++i)
        a.face(cosineAt(polygon[i], polygon[(i + 1) % N], polygon[(i + N - 1) % N]));
}

template<std::size_t N, std::size_t E>
double
edgeRatio(const std::array<Vec3, N>& p, const int (&edges)[E][2])
{
    double lo = 1e300, hi = 0;
    for (const auto& e : edges) {
        const double l = norm(sub(p[e[1]], p[e[0]]));
        lo = std::min(lo, l);
        hi = std::max(hi, l);
    }
    return lo > 0 ? hi / lo : INFINITY;
}

double
tetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    return det(sub(b, a), sub(c, a), sub(d, a)) / 6.0;
}

// A tet's six edge lengths, computed once: the face angles, the corner Jacobians and the edge
// ratio all divide by them (46 square roots a tet otherwise). norm(b - a) and norm(a - b) are
// the same bits, so every measure is exactly what it was with its own norms.
struct TetEdgeLengths
{
    double l[4][4];

    explicit TetEdgeLengths(const std::array<Vec3, 4>& p)
    {
        for (int i = 0; i < 4; ++i) {
            l[i][i] = 0;
            for (int j = i + 1; j < 4; ++j) l[i][j] = l[j][i] = norm(sub(p[j], p[i]));
        }
    }
};

// cosineAt with the lengths of (at, p) and (at, q) given.
double
cosineAt(const Vec3& at, const Vec3& p, const Vec3& q, double nu, double nv)
{
    if (!(nu > 0 && nv > 0)) return 1;
    return std::clamp(dot(sub(p, at), sub(q, at)) / (nu * nv), -1.0, 1.0);
}

}  // namespace

ElementQuality
tetQuality(const std::array<Vec3, 4>& p, TetMeasures measures)
{
    const bool all = measures == TetMeasures::ALL;
    ElementQuality q;
    AngleCosines angles;
    const TetEdgeLengths edge(p);
    const Vec3 a = sub(p[1], p[0]), b = sub(p[2], p[0]), c = sub(p[3], p[0]);
    const double d = det(a, b, c);
    q.volume = d / 6.0;
    // Corners with their edges in the order that makes det positive for a positive tet.
    const int corner[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    q.scaledJacobian = 1e300;
    for (const auto& k : corner) {
        const double l = edge.l[k[0]][k[1]] * edge.l[k[0]][k[2]] * edge.l[k[0]][k[3]];
        const double jacobian = l > 0
            ? det(sub(p[k[1]], p[k[0]]), sub(p[k[2]], p[k[0]]), sub(p[k[3]], p[k[0]])) / l
            : 0.0;
        q.scaledJacobian = std::min(q.scaledJacobian, std::sqrt(2.0) * jacobian);
    }
    // The faces, all wound the same way, so the angle between two faces along their common edge
    // is 180 degrees minus the angle between their normals: six dihedrals from four normals.
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    std::array<Vec3, 4> normal;
    std::array<double, 4> length;
    double area = 0;
    for (int i = 0; i < 4; ++i) {
        const int f[3] = {faces[i][0], faces[i][1], faces[i][2]};
        for (int v = 0; v < 3; ++v) {
            const int at = f[v], next = f[(v + 1) % 3], prev = f[(v + 2) % 3];
            angles.face(cosineAt(p[at], p[next], p[prev], edge.l[at][next], edge.l[at][prev]));
        }
        normal[i] = cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]]));
        length[i] = norm(normal[i]);
        area += 0.5 * length[i];
    }
    for (int i = 0; i < 4 && all; ++i) {
        for (int j = i + 1; j < 4; ++j) {
            const double l = length[i] * length[j];
            angles.dihedral(l > 0 ? std::clamp(-dot(normal[i], normal[j]) / l, -1.0, 1.0) : 1.0);
        }
    }
    double shortest = 1e300, longest = 0;
    for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
            shortest = std::min(shortest, edge.l[i][j]);
            longest = std::max(longest, edge.l[i][j]);
        }
    }
    q.edgeRatio = shortest > 0 ? longest / shortest : INFINITY;
    // Circumradius from the edges at p0; inradius 3V / area.
    Vec3 num{0, 0, 0};
    const Vec3 bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
    for (int k = 0; k < 3; ++k) num[k] = dot(a, a) * bc[k] + dot(b, b) * ca[k] + dot(c, c) * ab[k];
    if (d != 0 && area > 0) {
        const double R = norm(num) / (2.0 * std::abs(d));
        if (all) {
            const double r = 3.0 * std::abs(q.volume) / area;
            q.radiusRatio = R / (3.0 * r);
        }
        q.shapeFactor = q.volume / (8.0 * R * R * R / (9.0 * std::sqrt(3.0)));
    } else {
        if (all) q.radiusRatio = INFINITY;
        q.shapeFactor = 0;
    }
    angles.store(q);
    return q;
}

ElementQuality
pyramidQuality(const std::array<Vec3, 5>& p)
{
    ElementQuality q;
    AngleCosines angles;
    const Vec3& apex = p[4];
    q.volume = tetVolume(p[0], p[1], p[2], apex) + tetVolume(p[0], p[2], p[3], apex);
    q.scaledJacobian = 1e300;
    for (int i = 0; i < 4; ++i) {
        const Vec3& b = p[i];
        q.scaledJacobian = std::min(q.scaledJacobian,
            std::sqrt(2.0) *
                cornerJacobian(sub(p[(i + 1) % 4], b), sub(p[(i + 3) % 4], b), sub(apex, b)));
    }
    Vec3 u, v, w;
    for (int k = 0; k < 3; ++k) {
        u[k] = 0.5 * (p[1][k] + p[2][k] - p[0][k] - p[3][k]);
        v[k] = 0.5 * (p[2][k] + p[3][k] - p[0][k] - p[1][k]);
        w[k] = apex[k] - 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    }
    q.scaledJacobian = std::min(q.scaledJacobian, cornerJacobian(u, v, w));
    faceAngles(angles, std::array{p[0], p[1], p[2], p[3]});
    for (int i = 0; i < 4; ++i) {
        faceAngles(angles, std::array{p[i], p[(i + 1) % 4], apex});
        angles.dihedral(dihedralCosine(p[i], p[(i + 1) % 4], p[(i + 2) % 4], apex));  // base edge
        angles.dihedral(
            dihedralCosine(p[i], apex, p[(i + 3) % 4], p[(i + 1) % 4]));  // lateral edge
    }
    const int edges[8][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
    q.edgeRatio = edgeRatio(p, edges);
    angles.store(q);
    return q;
}

ElementQuality
hexQuality(const std::array<Vec3, 8>& p)
{
    ElementQuality q;
    AngleCosines angles;
    const int tets[6][4] = {
        {0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
    for (const auto& t : tets) q.volume += tetVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    // Each corner's three neighbours, right-handed for a positive hex.
    int corner[8][4];
    for (int i = 0; i < 4; ++i) {
        const int nb[4] = {i, (i + 1) % 4, (i + 3) % 4, i + 4};
        const int nt[4] = {i + 4, (i + 3) % 4 + 4, (i + 1) % 4 + 4, i};
        std::copy(nb, nb + 4, corner[i]);
        std::copy(nt, nt + 4, corner[i + 4]);
    }
    q.scaledJacobian = 1e300;
    for (const auto& k : corner) {
        const Vec3 e1 = sub(p[k[1]], p[k[0]]), e2 = sub(p[k[2]], p[k[0]]),
                   e3 = sub(p[k[3]], p[k[0]]);
        q.scaledJacobian = std::min(q.scaledJacobian, cornerJacobian(e1, e2, e3));
        // Dihedrals along the corner's three edges, between the faces through the other two.
        angles.dihedral(dihedralCosine(p[k[0]], p[k[1]], p[k[2]], p[k[3]]));
        angles.dihedral(dihedralCosine(p[k[0]], p[k[2]], p[k[1]], p[k[3]]));
        angles.dihedral(dihedralCosine(p[k[0]], p[k[3]], p[k[1]], p[k[2]]));
    }
    const int faces[6][4] = {
        {0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    for (const auto& f : faces) faceAngles(angles, std::array{p[f[0]], p[f[1]], p[f[2]], p[f[3]]});
    const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4},
        {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    q.edgeRatio = edgeRatio(p, edges);
    angles.store(q);
    return q;
}

bool
isErrorElement(const ElementQuality& q)
{
    return !(q.volume > 0) || !(q.scaledJacobian > 0);
}

bool
isWarningElement(ElementShape shape, const ElementQuality& q, const QualityCriteria& c)
{
    if (q.edgeRatio > c.edgeRatioMax) return true;
    if (shape == ElementShape::HEX)
        return q.minFaceAngle < c.hexFaceAngleMin || q.maxFaceAngle > c.hexFaceAngleMax;
    if (shape == ElementShape::TET && q.shapeFactor < c.tetShapeFactorMin) return true;
    return q.minFaceAngle < c.tetFaceAngleMin || q.maxFaceAngle > c.tetFaceAngleMax;
}

double
warningMargin(ElementShape shape, const ElementQuality& q, const QualityCriteria& c)
{
    const bool hex = shape == ElementShape::HEX;
    const double angleMin = hex ? c.hexFaceAngleMin : c.tetFaceAngleMin,
                 angleMax = hex ? c.hexFaceAngleMax : c.tetFaceAngleMax;
    double margin = std::min({c.edgeRatioMax / q.edgeRatio, q.minFaceAngle / angleMin,
        (180.0 - q.maxFaceAngle) / (180.0 - angleMax)});
    if (shape == ElementShape::TET) margin = std::min(margin, q.shapeFactor / c.tetShapeFactorMin);
    return margin;
}

bool
isStrictWarningElement(ElementShape shape, const ElementQuality& q, const QualityCriteria& c)
{
    if (q.minDihedral < c.strictDihedralMin || q.maxDihedral > c.strictDihedralMax) return true;
    if (shape == ElementShape::TET && q.radiusRatio > c.strictRadiusRatioMax) return true;
    return q.scaledJacobian < c.strictScaledJacobianMin;
}

}  // namespace vdbmesh
