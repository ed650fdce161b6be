#include "vdbmesh/element_quality.h"

#include "vec3.h"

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
det(const Point3& a, const Point3& b, const Point3& c)
{
    return dot(a, cross(b, c));
}

// Angle at vertex `at` between the directions to p and q, degrees (0 if an edge is degenerate).
double
angleAt(const Point3& at, const Point3& p, const Point3& q)
{
    const Point3 u = sub(p, at), v = sub(q, at);
    const double nu = norm(u), nv = norm(v);
    if (!(nu > 0 && nv > 0)) return 0;
    return std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * kDeg;
}

// The dihedral angle along edge (a, b) between the faces through p and through q: the angle
// between p - a and q - a, both projected perpendicular to the edge.
double
dihedral(const Point3& a, const Point3& b, const Point3& p, const Point3& q)
{
    const Point3 e = sub(b, a);
    const double ee = dot(e, e);
    if (!(ee > 0)) return 0;
    Point3 u = sub(p, a), v = sub(q, a);
    const double fu = dot(u, e) / ee, fv = dot(v, e) / ee;
    for (int k = 0; k < 3; ++k) {
        u[k] -= fu * e[k];
        v[k] -= fv * e[k];
    }
    const double nu = norm(u), nv = norm(v);
    if (!(nu > 0 && nv > 0)) return 0;
    return std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * kDeg;
}

// det / product of lengths; 0 if an edge is degenerate.
double
cornerJacobian(const Point3& e1, const Point3& e2, const Point3& e3)
{
    const double l = norm(e1) * norm(e2) * norm(e3);
    return l > 0 ? det(e1, e2, e3) / l : 0.0;
}

void
faceAngles(ElementQuality& q, const std::vector<Point3>& polygon)
{
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double a = angleAt(polygon[i], polygon[(i + 1) % n], polygon[(i + n - 1) % n]);
        q.minFaceAngle = std::min(q.minFaceAngle, a);
        q.maxFaceAngle = std::max(q.maxFaceAngle, a);
    }
}

void
addDihedral(ElementQuality& q, double angle)
{
    q.minDihedral = std::min(q.minDihedral, angle);
    q.maxDihedral = std::max(q.maxDihedral, angle);
}

template<std::size_t N, std::size_t E>
double
edgeRatio(const std::array<Point3, N>& p, const int (&edges)[E][2])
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
tetVolume(const Point3& a, const Point3& b, const Point3& c, const Point3& d)
{
    return det(sub(b, a), sub(c, a), sub(d, a)) / 6.0;
}

}  // namespace

ElementQuality
tetQuality(const std::array<Point3, 4>& p)
{
    ElementQuality q;
    const Point3 a = sub(p[1], p[0]), b = sub(p[2], p[0]), c = sub(p[3], p[0]);
    const double d = det(a, b, c);
    q.volume = d / 6.0;
    // Corners with their edges in the order that makes det positive for a positive tet.
    const int corner[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    q.scaledJacobian = 1e300;
    for (const auto& k : corner) {
        q.scaledJacobian = std::min(q.scaledJacobian, std::sqrt(2.0) * cornerJacobian(sub(p[k[1]], p[k[0]]), sub(p[k[2]], p[k[0]]), sub(p[k[3]], p[k[0]])));
    }
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    double area = 0;
    for (const auto& f : faces) {
        faceAngles(q, {p[f[0]], p[f[1]], p[f[2]]});
        area += 0.5 * norm(cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]])));
    }
    const int edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (const auto& e : edges) {
        int others[2], n = 0;
        for (int v = 0; v < 4; ++v) {
            if (v != e[0] && v != e[1]) others[n++] = v;
        }
        addDihedral(q, dihedral(p[e[0]], p[e[1]], p[others[0]], p[others[1]]));
    }
    q.edgeRatio = edgeRatio(p, edges);
    // Circumradius from the edges at p0; inradius 3V / area.
    Point3 num{0, 0, 0};
    const Point3 bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
    for (int k = 0; k < 3; ++k) num[k] = dot(a, a) * bc[k] + dot(b, b) * ca[k] + dot(c, c) * ab[k];
    if (d != 0 && area > 0) {
        const double R = norm(num) / (2.0 * std::abs(d));
        const double r = 3.0 * std::abs(q.volume) / area;
        q.radiusRatio = R / (3.0 * r);
        q.shapeFactor = q.volume / (8.0 * R * R * R / (9.0 * std::sqrt(3.0)));
    } else {
        q.radiusRatio = INFINITY;
        q.shapeFactor = 0;
    }
    return q;
}

ElementQuality
pyramidQuality(const std::array<Point3, 5>& p)
{
    ElementQuality q;
    const Point3& apex = p[4];
    q.volume = tetVolume(p[0], p[1], p[2], apex) + tetVolume(p[0], p[2], p[3], apex);
    q.scaledJacobian = 1e300;
    for (int i = 0; i < 4; ++i) {
        const Point3& b = p[i];
        q.scaledJacobian = std::min(q.scaledJacobian, std::sqrt(2.0) * cornerJacobian(sub(p[(i + 1) % 4], b), sub(p[(i + 3) % 4], b), sub(apex, b)));
    }
    Point3 u, v, w;
    for (int k = 0; k < 3; ++k) {
        u[k] = 0.5 * (p[1][k] + p[2][k] - p[0][k] - p[3][k]);
        v[k] = 0.5 * (p[2][k] + p[3][k] - p[0][k] - p[1][k]);
        w[k] = apex[k] - 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    }
    q.scaledJacobian = std::min(q.scaledJacobian, cornerJacobian(u, v, w));
    faceAngles(q, {p[0], p[1], p[2], p[3]});
    for (int i = 0; i < 4; ++i) {
        faceAngles(q, {p[i], p[(i + 1) % 4], apex});
        addDihedral(q, dihedral(p[i], p[(i + 1) % 4], p[(i + 2) % 4], apex));       // base edge
        addDihedral(q, dihedral(p[i], apex, p[(i + 3) % 4], p[(i + 1) % 4]));       // lateral edge
    }
    const int edges[8][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
    q.edgeRatio = edgeRatio(p, edges);
    return q;
}

ElementQuality
hexQuality(const std::array<Point3, 8>& p)
{
    ElementQuality q;
    const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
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
        const Point3 e1 = sub(p[k[1]], p[k[0]]), e2 = sub(p[k[2]], p[k[0]]), e3 = sub(p[k[3]], p[k[0]]);
        q.scaledJacobian = std::min(q.scaledJacobian, cornerJacobian(e1, e2, e3));
        // Dihedrals along the corner's three edges, between the faces through the other two.
        addDihedral(q, dihedral(p[k[0]], p[k[1]], p[k[2]], p[k[3]]));
        addDihedral(q, dihedral(p[k[0]], p[k[2]], p[k[1]], p[k[3]]));
        addDihedral(q, dihedral(p[k[0]], p[k[3]], p[k[1]], p[k[2]]));
    }
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    for (const auto& f : faces) faceAngles(q, {p[f[0]], p[f[1]], p[f[2]], p[f[3]]});
    const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    q.edgeRatio = edgeRatio(p, edges);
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
    if (shape == ElementShape::HEX) return q.minFaceAngle < c.hexFaceAngleMin || q.maxFaceAngle > c.hexFaceAngleMax;
    if (shape == ElementShape::TET && q.shapeFactor < c.tetShapeFactorMin) return true;
    return q.minFaceAngle < c.tetFaceAngleMin || q.maxFaceAngle > c.tetFaceAngleMax;
}

bool
isStrictWarningElement(ElementShape shape, const ElementQuality& q, const QualityCriteria& c)
{
    if (q.minDihedral < c.strictDihedralMin || q.maxDihedral > c.strictDihedralMax) return true;
    if (shape == ElementShape::TET && q.radiusRatio > c.strictRadiusRatioMax) return true;
    return q.scaledJacobian < c.strictScaledJacobianMin;
}

}  // namespace vdbmesh
