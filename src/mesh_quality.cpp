#include "vdbmesh/mesh_quality.h"

#include <nlohmann/json.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace vdbmesh {

namespace {

struct Histogram
{
    double lo, hi;
    int bins;
};

// The ranges the histograms cover (values outside land in the end bins).
constexpr Histogram kJacobian{-1, 1, 20}, kAngle{0, 180, 18}, kEdgeRatio{1, 11, 10}, kRadiusRatio{1, 6, 10}, kShape{0, 1, 10};

MeasureRange
startRange(const Histogram& h)
{
    MeasureRange r;
    r.min = INFINITY;
    r.max = -INFINITY;
    r.lo = h.lo;
    r.hi = h.hi;
    r.histogram.assign(std::size_t(h.bins), 0);
    return r;
}

void
add(MeasureRange& r, double v)
{
    r.min = std::min(r.min, v);
    r.max = std::max(r.max, v);
    r.mean += v;
    const int bins = int(r.histogram.size());
    const double t = (v - r.lo) / (r.hi - r.lo) * bins;
    // Clamped as a double: a huge finite t does not fit an int (fuzz finding).
    const int b = std::isfinite(t) ? int(std::clamp(std::floor(t), 0.0, double(bins - 1))) : (t > 0 ? bins - 1 : 0);
    ++r.histogram[std::size_t(b)];
}

nlohmann::json
rangeJson(const MeasureRange& r)
{
    auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    return {{"min", finite(r.min)}, {"max", finite(r.max)}, {"mean", finite(r.mean)}, {"histogram", r.histogram},
        {"histogram_range", {r.lo, r.hi}}};
}

// Faces of each shape as corner positions (ABAQUS order).
const std::vector<std::vector<int>>&
facesOf(ElementShape s)
{
    static const std::vector<std::vector<int>> tet = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    static const std::vector<std::vector<int>> pyramid = {{0, 1, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    static const std::vector<std::vector<int>> hex = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    return s == ElementShape::TET ? tet : s == ElementShape::PYRAMID ? pyramid : hex;
}

void
countFaces(const CornerMesh& mesh, MeshQuality& q)
{
    using Key = std::array<std::uint32_t, 4>;
    std::vector<Key> faces;
    std::vector<Key> quads;   // each quad face's corners in cyclic order, for the transition test
    for (std::size_t e = 0; e < mesh.shapes.size(); ++e) {
        for (const auto& f : facesOf(mesh.shapes[e])) {
            Key k{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu};
            for (std::size_t i = 0; i < f.size(); ++i) k[i] = mesh.corners[e][std::size_t(f[i])];
            if (f.size() == 4) quads.push_back(k);
            std::sort(k.begin(), k.end());
            faces.push_back(k);
        }
    }
    std::sort(faces.begin(), faces.end());
    std::vector<Key> single;
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j] == faces[i]) ++j;
        if (j - i == 1) {
            ++q.boundaryFaces;
            single.push_back(faces[i]);
        } else if (j - i == 2) {
            ++q.interiorFaces;
        } else {
            ++q.oversharedFaces;
        }
        i = j;
    }
    // A quad met by the two triangles of a diagonal split is a transition face, not boundary.
    auto tri = [](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        Key k{a, b, c, 0xffffffffu};
        std::sort(k.begin(), k.end());
        return k;
    };
    auto unmatched = [&](const Key& k) { return std::binary_search(single.begin(), single.end(), k); };
    for (const auto& c : quads) {
        Key sorted = c;
        std::sort(sorted.begin(), sorted.end());
        if (!unmatched(sorted)) continue;
        const bool split02 = unmatched(tri(c[0], c[1], c[2])) && unmatched(tri(c[0], c[2], c[3]));
        const bool split13 = unmatched(tri(c[1], c[2], c[3])) && unmatched(tri(c[1], c[3], c[0]));
        if (split02 || split13) {
            ++q.transitionFaces;
            q.boundaryFaces -= 3;   // the quad and its two triangles were counted as boundary
        }
    }
}

}  // namespace

CornerMesh
cornerMeshOf(const VolumeMesh& mesh)
{
    CornerMesh c;
    c.nodes = mesh.nodes;
    const bool q = mesh.quadratic();
    auto add = [&](const std::vector<std::uint32_t>& conn, int n, ElementShape s, const char* type) {
        for (std::size_t e = 0; e + std::size_t(n) <= conn.size(); e += std::size_t(n)) {
            std::array<std::uint32_t, 8> k{};
            std::copy(&conn[e], &conn[e] + n, k.begin());
            c.shapes.push_back(s);
            c.corners.push_back(k);
            c.typeNames.push_back(type);
        }
    };
    add(mesh.hexes, 8, ElementShape::HEX, q ? "C3D20R" : "C3D8");
    add(mesh.tets, 4, ElementShape::TET, q ? "C3D10" : "C3D4");
    add(mesh.pyramids, 5, ElementShape::PYRAMID, q ? "C3D20R (pyramid)" : "C3D5");
    return c;
}

CornerMesh
cornerMeshOf(const InpDeck& deck)
{
    CornerMesh c;
    c.nodes = deck.nodes;
    for (const auto& block : deck.elements) {
        const int n = block.type->nodes;
        for (std::size_t e = 0; e < block.ids.size(); ++e) {
            const std::uint32_t* k = &block.connectivity[e * std::size_t(n)];
            std::array<std::uint32_t, 8> corners{};
            ElementShape shape;
            std::string name = block.type->name;
            if (n == 4 || n == 10) {
                shape = ElementShape::TET;
                std::copy(k, k + 4, corners.begin());
            } else if (n == 5) {
                shape = ElementShape::PYRAMID;
                std::copy(k, k + 5, corners.begin());
            } else if (k[4] == k[5] && k[4] == k[6] && k[4] == k[7]) {
                shape = ElementShape::PYRAMID;   // collapsed brick: judged by the pyramid's own map
                std::copy(k, k + 5, corners.begin());
                name += " (pyramid)";
            } else {
                shape = ElementShape::HEX;
                std::copy(k, k + 8, corners.begin());
            }
            c.shapes.push_back(shape);
            c.corners.push_back(corners);
            c.typeNames.push_back(name);
        }
    }
    return c;
}

MeshQuality
measureMeshQuality(const CornerMesh& mesh, const QualityCriteria& criteria)
{
    const std::size_t n = mesh.shapes.size();
    std::vector<ElementQuality> measured(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t e = r.begin(); e < r.end(); ++e) {
            auto at = [&](int i) {
                const std::size_t v = mesh.corners[e][std::size_t(i)];
                return Point3{mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
            };
            switch (mesh.shapes[e]) {
            case ElementShape::TET: measured[e] = tetQuality({at(0), at(1), at(2), at(3)}); break;
            case ElementShape::PYRAMID: measured[e] = pyramidQuality({at(0), at(1), at(2), at(3), at(4)}); break;
            case ElementShape::HEX: measured[e] = hexQuality({at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7)}); break;
            }
        }
    });
    // Serial accumulation in element order: the sums, and so the report, never depend on threads.
    MeshQuality q;
    q.criteria = criteria;
    std::map<std::string, TypeQuality> byType;
    for (std::size_t e = 0; e < n; ++e) {
        auto found = byType.find(mesh.typeNames[e]);
        if (found == byType.end()) {
            TypeQuality t;
            t.type = mesh.typeNames[e];
            t.scaledJacobian = startRange(kJacobian);
            t.minDihedral = t.maxDihedral = t.minFaceAngle = t.maxFaceAngle = startRange(kAngle);
            t.edgeRatio = startRange(kEdgeRatio);
            t.radiusRatio = startRange(kRadiusRatio);
            t.shapeFactor = startRange(kShape);
            found = byType.emplace(t.type, t).first;
        }
        TypeQuality& t = found->second;
        const ElementQuality& m = measured[e];
        ++t.elements;
        t.volume += m.volume;
        const bool error = isErrorElement(m);
        t.errors += error;
        t.warnings += !error && isWarningElement(mesh.shapes[e], m, criteria);
        t.strictWarnings += !error && isStrictWarningElement(mesh.shapes[e], m, criteria);
        add(t.scaledJacobian, m.scaledJacobian);
        add(t.minDihedral, m.minDihedral);
        add(t.maxDihedral, m.maxDihedral);
        add(t.minFaceAngle, m.minFaceAngle);
        add(t.maxFaceAngle, m.maxFaceAngle);
        add(t.edgeRatio, m.edgeRatio);
        if (mesh.shapes[e] == ElementShape::TET) {
            add(t.radiusRatio, m.radiusRatio);
            add(t.shapeFactor, m.shapeFactor);
        }
    }
    for (auto& [name, t] : byType) {
        for (MeasureRange* r : {&t.scaledJacobian, &t.minDihedral, &t.maxDihedral, &t.minFaceAngle, &t.maxFaceAngle, &t.edgeRatio}) {
            r->mean /= double(t.elements);
        }
        const std::uint64_t tets = std::accumulate(t.radiusRatio.histogram.begin(), t.radiusRatio.histogram.end(), std::uint64_t(0));
        if (tets) {
            t.radiusRatio.mean /= double(tets);
            t.shapeFactor.mean /= double(tets);
        }
        q.elements += t.elements;
        q.errors += t.errors;
        q.warnings += t.warnings;
        q.strictWarnings += t.strictWarnings;
        q.volume += t.volume;
        q.types.push_back(t);
    }
    countFaces(mesh, q);
    return q;
}

nlohmann::json
qualityJson(const MeshQuality& q)
{
    auto percent = [](std::uint64_t part, std::uint64_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; };
    nlohmann::json types = nlohmann::json::array();
    for (const auto& t : q.types) {
        nlohmann::json row = {{"type", t.type}, {"elements", t.elements}, {"volume_mm3", t.volume}, {"errors", t.errors},
            {"warnings", t.warnings}, {"warnings_percent", percent(t.warnings, t.elements)},
            {"strict_warnings", t.strictWarnings}, {"scaled_jacobian", rangeJson(t.scaledJacobian)},
            {"min_dihedral_deg", rangeJson(t.minDihedral)}, {"max_dihedral_deg", rangeJson(t.maxDihedral)},
            {"min_face_angle_deg", rangeJson(t.minFaceAngle)}, {"max_face_angle_deg", rangeJson(t.maxFaceAngle)},
            {"edge_ratio", rangeJson(t.edgeRatio)}};
        if (t.type.rfind("C3D4", 0) == 0 || t.type.rfind("C3D10", 0) == 0) {
            row["radius_ratio"] = rangeJson(t.radiusRatio);
            row["shape_factor"] = rangeJson(t.shapeFactor);
        }
        types.push_back(row);
    }
    const QualityCriteria& c = q.criteria;
    return {{"elements", q.elements}, {"volume_mm3", q.volume}, {"errors", q.errors}, {"warnings", q.warnings},
        {"warnings_percent", percent(q.warnings, q.elements)}, {"strict_warnings", q.strictWarnings},
        {"strict_warnings_percent", percent(q.strictWarnings, q.elements)}, {"types", types},
        {"faces", {{"boundary", q.boundaryFaces}, {"interior", q.interiorFaces}, {"overshared", q.oversharedFaces},
                      {"transition", q.transitionFaces}}},
        {"criteria",
            {{"error", "volume <= 0 or scaled Jacobian <= 0"},
                {"warning_tet", {{"shape_factor_below", c.tetShapeFactorMin}, {"face_angle_outside_deg", {c.tetFaceAngleMin, c.tetFaceAngleMax}},
                                    {"edge_ratio_above", c.edgeRatioMax}}},
                {"warning_hex", {{"face_angle_outside_deg", {c.hexFaceAngleMin, c.hexFaceAngleMax}}, {"edge_ratio_above", c.edgeRatioMax}}},
                {"warning_pyramid", {{"face_angle_outside_deg", {c.tetFaceAngleMin, c.tetFaceAngleMax}}, {"edge_ratio_above", c.edgeRatioMax}}},
                {"strict", {{"dihedral_outside_deg", {c.strictDihedralMin, c.strictDihedralMax}},
                               {"radius_ratio_above", c.strictRadiusRatioMax}, {"scaled_jacobian_below", c.strictScaledJacobianMin}}}}}};
}

std::string
qualityTable(const MeshQuality& q)
{
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%-18s %10s %12s %8s %8s %8s %8s %9s %9s\n", "type", "elements", "volume mm3", "min SJ",
        "min dih", "max dih", "errors", "warn %", "strict %");
    out += line;
    auto row = [&](const std::string& name, std::uint64_t n, double volume, double sj, double lo, double hi, std::uint64_t errors,
                   std::uint64_t warnings, std::uint64_t strict) {
        const double w = n ? 100.0 * double(warnings) / double(n) : 0, s = n ? 100.0 * double(strict) / double(n) : 0;
        std::snprintf(line, sizeof line, "%-18s %10llu %12.6g %8.3f %8.2f %8.2f %8llu %9.3f %9.3f\n", name.c_str(),
            static_cast<unsigned long long>(n), volume, sj, lo, hi, static_cast<unsigned long long>(errors), w, s);
        out += line;
    };
    double sj = INFINITY, lo = INFINITY, hi = -INFINITY;
    for (const auto& t : q.types) {
        row(t.type, t.elements, t.volume, t.scaledJacobian.min, t.minDihedral.min, t.maxDihedral.max, t.errors, t.warnings, t.strictWarnings);
        sj = std::min(sj, t.scaledJacobian.min);
        lo = std::min(lo, t.minDihedral.min);
        hi = std::max(hi, t.maxDihedral.max);
    }
    row("all", q.elements, q.volume, sj, lo, hi, q.errors, q.warnings, q.strictWarnings);
    std::snprintf(line, sizeof line, "faces: %llu boundary, %llu interior, %llu transition, %llu shared by more than two\n",
        static_cast<unsigned long long>(q.boundaryFaces), static_cast<unsigned long long>(q.interiorFaces),
        static_cast<unsigned long long>(q.transitionFaces), static_cast<unsigned long long>(q.oversharedFaces));
    out += line;
    return out;
}

}  // namespace vdbmesh
