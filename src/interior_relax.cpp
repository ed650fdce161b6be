// Interior-node relaxation (interior_relax.h): which nodes may move, how a star is scored,
// and the local search for a better position.
#include "vdbmesh/interior_relax.h"

#include "face_key.h"
#include "hex_split.h"
#include "mesh_elements.h"

#include "vdbmesh/corner_warp.h"
#include "vdbmesh/element_quality.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace vdbmesh {

namespace {

using detail::MeshElements;
using detail::NodeElements;

struct StarScore
{
    bool valid = true;
    std::uint64_t warnings = 0;
    double margin = std::numeric_limits<double>::infinity();

    bool betterThan(const StarScore& o) const
    {
        if (!valid) return false;
        return warnings < o.warnings || (warnings == o.warnings && margin > o.margin);
    }
};

// The tets around one node, each with the slot the node takes in it.
struct Star
{
    std::vector<std::uint64_t> tets;
    std::vector<int> slot;
};

// The star of v when v may move: every element at v a tet, every face at v shared by two.
bool
movableStar(const MeshElements& elements, const NodeElements& stars, std::uint32_t v, Star& star)
{
    star.tets.clear();
    star.slot.clear();
    std::vector<detail::FaceKey> faces;
    for (std::uint64_t j = stars.first[v]; j < stars.first[v + 1]; ++j) {
        const std::uint64_t e = stars.elements[j];
        if (!elements.isTet(e)) return false;
        const std::uint32_t* n = elements.nodes(e);
        const int at = int(std::find(n, n + 4, v) - n);
        star.tets.push_back(e);
        star.slot.push_back(at);
        for (int skip = 0; skip < 4; ++skip) {
            if (skip == at) continue;   // the face opposite v is not at v
            std::array<std::uint32_t, 4> f{};
            for (int i = 0, k = 0; i < 4; ++i) {
                if (i != skip) f[std::size_t(k++)] = n[i];
            }
            faces.push_back(detail::FaceKey::of(f, 3));
        }
    }
    if (star.tets.empty()) return false;
    std::sort(faces.begin(), faces.end());
    for (std::size_t i = 0; i < faces.size(); i += 2) {
        if (i + 1 >= faces.size() || faces[i] != faces[i + 1]) return false;   // a boundary face
        if (i + 2 < faces.size() && faces[i + 2] == faces[i]) return false;    // a face of three tets
    }
    return true;
}

// The star scored with v at p; `strict` (a new position) also demands a scaled Jacobian above
// kMinWarpedJacobian everywhere.
StarScore
scoreAt(const MeshElements& elements, const Star& star, const Point3& p, bool strict)
{
    StarScore s;
    for (std::size_t k = 0; k < star.tets.size(); ++k) {
        const std::uint32_t* n = elements.nodes(star.tets[k]);
        std::array<Point3, 4> corners;
        for (int i = 0; i < 4; ++i) corners[std::size_t(i)] = i == star.slot[k] ? p : elements.position(n[i]);
        const ElementQuality q = tetQuality(corners);
        if (strict && (isErrorElement(q) || !(q.scaledJacobian > kMinWarpedJacobian))) {
            s.valid = false;
            return s;
        }
        s.warnings += isWarningElement(ElementShape::TET, q);
        s.margin = std::min(s.margin, warningMargin(ElementShape::TET, q));
    }
    return s;
}

Point3
along(const Point3& from, const Point3& to, double t)
{
    return {from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]), from[2] + t * (to[2] - from[2])};
}

// Compass steps start at this fraction of the node's mean edge and halve this many times.
constexpr double kFirstCompassStep = 0.25;
constexpr int kCompassHalvings = 4;
constexpr int kCompassMoves = 12;

// Moves v to the best position found, when it is better than v's own; true if it moved.
bool
improveNode(const MeshElements& elements, const Star& star, std::uint32_t v)
{
    const Point3 start = elements.position(v);
    StarScore best = scoreAt(elements, star, start, false);
    if (best.warnings == 0) return false;

    Point3 centroid{0, 0, 0};
    double meanEdge = 0;
    std::size_t neighbours = 0;
    for (std::size_t k = 0; k < star.tets.size(); ++k) {
        const std::uint32_t* n = elements.nodes(star.tets[k]);
        for (int i = 0; i < 4; ++i) {
            if (i == star.slot[k]) continue;
            const Point3 q = elements.position(n[i]);
            for (int a = 0; a < 3; ++a) centroid[std::size_t(a)] += q[std::size_t(a)];
            meanEdge += std::hypot(q[0] - start[0], q[1] - start[1], q[2] - start[2]);
            ++neighbours;
        }
    }
    for (double& c : centroid) c /= double(neighbours);
    meanEdge /= double(neighbours);

    Point3 at = start;
    for (const double t : {1.0, 0.5, 0.25}) {
        const Point3 p = along(start, centroid, t);
        const StarScore s = scoreAt(elements, star, p, true);
        if (s.betterThan(best)) {
            best = s;
            at = p;
        }
    }
    double step = kFirstCompassStep * meanEdge;
    for (int halvings = 0, moves = 0; halvings <= kCompassHalvings && moves < kCompassMoves && best.warnings > 0;) {
        Point3 bestHere = at;
        bool found = false;
        for (int axis = 0; axis < 3; ++axis) {
            for (const double sign : {1.0, -1.0}) {
                Point3 p = at;
                p[std::size_t(axis)] += sign * step;
                const StarScore s = scoreAt(elements, star, p, true);
                if (s.betterThan(best)) {
                    best = s;
                    bestHere = p;
                    found = true;
                }
            }
        }
        if (found) {
            at = bestHere;
            ++moves;
        } else {
            step *= 0.5;
            ++halvings;
        }
    }
    if (at == start) return false;
    elements.setPosition(v, at);
    return true;
}

}  // namespace

InteriorRelaxReport
relaxInteriorNodes(VolumeMesh& mesh, const InteriorRelaxParams& params)
{
    if (params.passes < 0 || params.passes > kMaxRelaxPasses) {
        throw std::invalid_argument("relaxation passes must be in [0, 10]");
    }
    if (mesh.quadratic()) throw std::invalid_argument("cannot relax a quadratic mesh");
    InteriorRelaxReport report;
    if (params.passes == 0) return report;
    if (params.splitHexes) report.splitHexes = detail::splitHexesAtWarningCorners(mesh, params.geometry);
    const MeshElements elements(mesh);
    const NodeElements stars(elements);
    // Which tets are warning elements, kept up to date as nodes move: most nodes have none
    // around them and are passed over without building their star.
    std::vector<std::uint8_t> warning(mesh.tetCount());
    const std::uint64_t hexes = mesh.hexCount();
    auto flag = [&](std::uint64_t e) {
        warning[e - hexes] = isWarningElement(ElementShape::TET, elements.tetQualityOf(elements.nodes(e)));
    };
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(hexes, hexes + mesh.tetCount()),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t e = r.begin(); e != r.end(); ++e) flag(e);
        });
    Star star;
    for (int pass = 0; pass < params.passes; ++pass) {
        ++report.passes;
        std::uint64_t moves = 0;
        for (std::uint32_t v = 0; v < mesh.cornerNodes; ++v) {
            bool near = false;
            for (std::uint64_t j = stars.first[v]; j < stars.first[v + 1] && !near; ++j) {
                near = elements.isTet(stars.elements[j]) && warning[stars.elements[j] - hexes];
            }
            if (!near || !movableStar(elements, stars, v, star)) continue;
            ++report.candidates;
            if (!improveNode(elements, star, v)) continue;
            ++moves;
            for (std::uint64_t e : star.tets) flag(e);
        }
        report.moves += moves;
        if (moves == 0) break;
    }
    return report;
}

}  // namespace vdbmesh
