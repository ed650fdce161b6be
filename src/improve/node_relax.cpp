// Interior-node relaxation (node_relax.h): which nodes may move, how a star is scored,
// and the local search for a better position.
#include "vdbmesh/improve/node_relax.h"

#include "improve/coloured_passes.h"
#include "improve/hex_split.h"
#include "improve/node_colours.h"
#include "improve/slab_scope.h"
#include "improve/surface_index.h"
#include "improve/tet_stars.h"
#include "mesh/face_key.h"
#include "mesh/mesh_elements.h"
#include "vdbmesh/util/vec3.h"

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/quality/element_quality.h"
#include "vdbmesh/util/errors.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace vdbmesh {

namespace {

using detail::LeashedSurfaceIndex;
using detail::MeshElements;
using detail::SurfaceTriangle;
using detail::TetStars;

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

// The tets around one node, each with the slot the node takes in it. Their order decides only
// how soon a scoring gives up (scoreAt): its result does not depend on it, since warnings add
// up and the margin is a minimum.
struct Star
{
    std::vector<std::uint64_t> tets;
    std::vector<int> slot;

    // Tet k first, the others in their order.
    void toFront(std::size_t k)
    {
        std::rotate(
            tets.begin(), tets.begin() + std::ptrdiff_t(k), tets.begin() + std::ptrdiff_t(k) + 1);
        std::rotate(
            slot.begin(), slot.begin() + std::ptrdiff_t(k), slot.begin() + std::ptrdiff_t(k) + 1);
    }
    // The tets by rising margin[k] (ties in their order): the worst first.
    void sortBy(const std::vector<double>& margin)
    {
        order.clear();
        for (std::size_t k = 0; k < tets.size(); ++k) order.emplace_back(margin[k], k);
        std::sort(order.begin(), order.end());
        sortedTets.clear();
        sortedSlot.clear();
        for (const auto& o : order) {
            sortedTets.push_back(tets[o.second]);
            sortedSlot.push_back(slot[o.second]);
        }
        tets.swap(sortedTets);
        slot.swap(sortedSlot);
    }

private:
    std::vector<std::pair<double, std::size_t>> order;
    std::vector<std::uint64_t> sortedTets;
    std::vector<int> sortedSlot;
};

// What a scoring saw: the tet that ended it early, or every tet's margin when it ran through.
struct ScoreTrace
{
    std::size_t endedAt = 0;
    std::vector<double> margins;
};

// The star of v when v may move: every element at v a tet, every face at v shared by two
// tets or, with `fan`, a boundary face (all three nodes surface nodes), collected in `fan`.
// Without `fan` a boundary face makes v immovable.
bool
movableStar(const MeshElements& elements, const TetStars& stars, std::uint32_t v, Star& star,
    std::vector<detail::SurfaceTriangle>* fan = nullptr)
{
    star.tets.clear();
    star.slot.clear();
    if (fan) fan->clear();
    if (stars.touchesOtherElements(v)) return false;
    std::vector<std::pair<detail::FaceKey, detail::SurfaceTriangle>> faces;
    for (const std::uint32_t* it = stars.begin(v); it != stars.end(v); ++it) {
        const std::uint64_t e = *it;
        const std::uint32_t* n = elements.nodes(e);
        const int at = int(std::find(n, n + 4, v) - n);
        star.tets.push_back(e);
        star.slot.push_back(at);
        for (int skip = 0; skip < 4; ++skip) {
            if (skip == at) continue;  // the face opposite v is not at v
            detail::SurfaceTriangle t{};
            for (int i = 0, k = 0; i < 4; ++i) {
                if (i != skip) t[std::size_t(k++)] = n[i];
            }
            faces.emplace_back(detail::FaceKey::of({t[0], t[1], t[2], 0}, 3), t);
        }
    }
    if (star.tets.empty()) return false;
    std::sort(
        faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j].first == faces[i].first) ++j;
        if (j - i > 2) return false;  // a face of three tets
        if (j - i == 1) {
            const auto& t = faces[i].second;
            if (!fan || !elements.surfaceNode(t[0]) || !elements.surfaceNode(t[1]) ||
                !elements.surfaceNode(t[2]))
                return false;
            fan->push_back(t);
        }
        i = j;
    }
    return true;
}

// The star scored with v at p; `strict` (a new position) also demands a scaled Jacobian above
// kMinWarpedJacobian everywhere. With `toBeat`, scoring stops (invalid) as soon as the star
// cannot be better than it: warnings only add up and the margin only falls.
StarScore
scoreAt(const MeshElements& elements, const Star& star, const Vec3& p, bool strict,
    const StarScore* toBeat, ScoreTrace& trace)
{
    StarScore s;
    trace.margins.clear();
    const auto endAt = [&](std::size_t k) {
        s.valid = false;
        trace.endedAt = k;
        return s;
    };
    for (std::size_t k = 0; k < star.tets.size(); ++k) {
        const std::uint32_t* n = elements.nodes(star.tets[k]);
        std::array<Vec3, 4> corners;
        for (int i = 0; i < 4; ++i)
            corners[std::size_t(i)] = i == star.slot[k] ? p : elements.position(n[i]);
        if (strict && !(detail::sixTetVolume(corners[0], corners[1], corners[2], corners[3]) > 0.0))
            return endAt(k);  // the cheap test first
        const ElementQuality q = tetQuality(corners, TetMeasures::WARNING_CRITERIA);
        if (strict && (isErrorElement(q) || !(q.scaledJacobian > kMinWarpedJacobian)))
            return endAt(k);
        const double margin = warningMargin(ElementShape::TET, q);
        trace.margins.push_back(margin);
        s.warnings += isWarningElement(ElementShape::TET, q);
        s.margin = std::min(s.margin, margin);
        if (toBeat &&
            (s.warnings > toBeat->warnings ||
                (s.warnings == toBeat->warnings && s.margin <= toBeat->margin)))
            return endAt(k);
    }
    return s;
}

Vec3
along(const Vec3& from, const Vec3& to, double t)
{
    return {from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]),
        from[2] + t * (to[2] - from[2])};
}

// Where a node may go: anywhere (interior nodes), or within `radius` of `anchor` and within
// kLeashBox voxels of it along every index axis (boundary nodes, held near the SDF-1
// surface). The box keeps a boundary node inside its own star's cells however anisotropic the
// voxels, which the colours' argument needs (node_colours.h): for voxels that are about
// cubes the sphere lies inside the box. It is also the drift the surface index allows its
// triangles (LeashedSurfaceIndex): the nodes of a boundary triangle are edge nodes on this
// leash or lattice nodes with a boundary face, which never move.
constexpr double kLeashBox = 0.25;

struct Leash
{
    Vec3 anchor{};
    double radius = std::numeric_limits<double>::infinity();
    const ScanGeometry* geometry = nullptr;  // with a finite radius
    Vec3 anchorIndex{};

    Leash() = default;
    Leash(const Vec3& at, double r, const ScanGeometry& g)
        : anchor(at), radius(r), geometry(&g), anchorIndex(g.worldToIndex(at))
    {}

    bool holds(const Vec3& p) const
    {
        if (!(std::hypot(p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2]) <= radius))
            return false;
        if (!geometry) return true;
        const Vec3 q = geometry->worldToIndex(p);
        for (int a = 0; a < 3; ++a) {
            if (!(std::abs(q[std::size_t(a)] - anchorIndex[std::size_t(a)]) <= kLeashBox))
                return false;
        }
        return true;
    }
    Vec3 clamp(const Vec3& p) const
    {
        const double d = std::hypot(p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2]);
        const Vec3 inSphere = d <= radius ? p : along(anchor, p, radius / d);
        if (!geometry || holds(inSphere)) return inSphere;
        Vec3 q = geometry->worldToIndex(inSphere);
        for (int a = 0; a < 3; ++a) {
            const double c = anchorIndex[std::size_t(a)];
            q[std::size_t(a)] = std::clamp(q[std::size_t(a)], c - kLeashBox, c + kLeashBox);
        }
        return geometry->indexToWorld(q[0], q[1], q[2]);
    }
};

// Compass steps start at this fraction of the node's mean edge (or of the leash) and halve
// this many times.
constexpr double kFirstCompassStep = 0.25;
constexpr double kFirstLeashStep = 0.5;
constexpr int kCompassHalvings = 4;
constexpr int kCompassMoves = 12;

// The best position found for v within `leash`, when it is better than v's own.
std::optional<Vec3>
betterPosition(const MeshElements& elements, Star& star, std::uint32_t v, const Leash& leash)
{
    const Vec3 start = elements.position(v);
    ScoreTrace trace;
    StarScore best = scoreAt(elements, star, start, false, nullptr, trace);
    if (best.warnings == 0) return std::nullopt;
    // The worst tets first, so that scoring a poor position stops early; the centroid below
    // sums in this order.
    star.sortBy(trace.margins);

    Vec3 centroid{0, 0, 0};
    double meanEdge = 0;
    std::size_t neighbours = 0;
    for (std::size_t k = 0; k < star.tets.size(); ++k) {
        const std::uint32_t* n = elements.nodes(star.tets[k]);
        for (int i = 0; i < 4; ++i) {
            if (i == star.slot[k]) continue;
            const Vec3 q = elements.position(n[i]);
            for (int a = 0; a < 3; ++a) centroid[std::size_t(a)] += q[std::size_t(a)];
            meanEdge += std::hypot(q[0] - start[0], q[1] - start[1], q[2] - start[2]);
            ++neighbours;
        }
    }
    for (double& c : centroid) c /= double(neighbours);
    meanEdge /= double(neighbours);

    // A candidate scored: taken (valid) or not. Its worst tets go first for the next one, which
    // is usually next to it: all of them by margin when it was taken, else the tet that ended it.
    const auto scoreCandidate = [&](const Vec3& p) {
        const StarScore s = scoreAt(elements, star, p, true, &best, trace);
        if (s.valid) {
            star.sortBy(trace.margins);
        } else if (trace.endedAt > 0) {
            star.toFront(trace.endedAt);
        }
        return s;
    };
    Vec3 at = start;
    for (const double t : {1.0, 0.5, 0.25}) {
        const Vec3 p = leash.clamp(along(start, centroid, t));
        const StarScore s = scoreCandidate(p);
        if (s.betterThan(best)) {
            best = s;
            at = p;
        }
    }
    double step =
        std::isfinite(leash.radius) ? kFirstLeashStep * leash.radius : kFirstCompassStep * meanEdge;
    // Where the last compass move came from: scored, and worse than every later best, so
    // stepping back there cannot be better.
    std::optional<Vec3> cameFrom;
    for (int halvings = 0, moves = 0;
         halvings <= kCompassHalvings && moves < kCompassMoves && best.warnings > 0;) {
        Vec3 bestHere = at;
        bool found = false;
        for (int axis = 0; axis < 3; ++axis) {
            for (const double sign : {1.0, -1.0}) {
                Vec3 p = at;
                p[std::size_t(axis)] += sign * step;
                if (!leash.holds(p) || p == cameFrom) continue;
                const StarScore s = scoreCandidate(p);
                if (s.betterThan(best)) {
                    best = s;
                    bestHere = p;
                    found = true;
                }
            }
        }
        if (found) {
            cameFrom = at;
            at = bestHere;
            ++moves;
        } else {
            step *= 0.5;
            ++halvings;
        }
    }
    if (at == start) return std::nullopt;
    return at;
}

}  // namespace

void
checkRelaxPasses(int passes)
{
    if (passes < 0 || passes > kMaxRelaxPasses) {
        throw ParameterError("improve.relaxPasses", std::to_string(passes),
            "{improve.relaxPasses} must be in [0, 10]");
    }
}

void
checkRelaxShift(double shiftVoxels)
{
    if (!(shiftVoxels >= 0.0 && shiftVoxels <= kMaxRelaxShift)) {
        throw ParameterError("improve.relaxShift", parameterValue(shiftVoxels),
            "{improve.relaxShift} must be in [0, 0.25]");
    }
}

namespace detail {

NodeRelaxReport
relaxNodes(VolumeMesh& mesh, const NodeRelaxParams& params,
    const std::vector<std::uint8_t>& colours, std::vector<std::uint8_t>* warningTets,
    SlabScope* scope)
{
    checkRelaxPasses(params.passes);
    checkRelaxShift(params.boundaryShift);
    if (mesh.quadratic()) throw std::invalid_argument("cannot relax a quadratic mesh");
    NodeRelaxReport report;
    if (params.passes == 0) return report;
    if (params.splitHexes) report.splitHexes = splitHexesAtWarningCorners(mesh, params.geometry);
    const MeshElements elements(mesh);
    // Which tets are warning elements, kept up to date as nodes move: most nodes have none
    // around them and are passed over without building their star.
    std::vector<std::uint8_t> warning;
    const std::uint64_t hexes = mesh.hexCount();
    auto flag = [&](std::uint64_t e) {
        warning[e - hexes] =
            isWarningElement(ElementShape::TET, elements.tetQualityOf(elements.nodes(e)));
    };
    if (warningTets && !params.splitHexes && warningTets->size() == mesh.tetCount()) {
        warning = std::move(*warningTets);  // scored by the split
    } else {
        warning.resize(mesh.tetCount());
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(hexes, hexes + mesh.tetCount()),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t e = r.begin(); e != r.end(); ++e) flag(e);
            });
    }
    // Boundary nodes move only with a leash, and only where their new triangles meet no other
    // part of the boundary (surface_index.h): the anchors are where they start, and where the
    // index saw the triangles.
    const bool boundary = params.boundaryShift > 0.0;
    const std::uint64_t firstEdge = mesh.cornerNodes, lastEdge = mesh.cornerNodes + mesh.edgeNodes;
    const std::uint64_t last = boundary ? lastEdge : mesh.cornerNodes;
    const ColourClasses classes = colourClasses(mesh, colours, last);
    // Per node that may move, its warning tets: colours visit nodes all over the mesh, and
    // this small array is all most of them need read.
    std::vector<std::uint16_t> warningsAt(last);
    for (std::uint64_t t = 0; t < mesh.tetCount(); ++t) {
        if (!warning[t]) continue;
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t u = mesh.tets[4 * t + std::size_t(i)];
            if (u < last) ++warningsAt[u];
        }
    }
    // The tets of a node are found when it first has a warning tet at its colour's turn.
    TetStars stars(mesh, last);
    std::vector<std::uint32_t> unfound;
    std::optional<LeashedSurfaceIndex> surface;
    std::vector<Vec3> anchors;
    double radius = 0.0;
    if (boundary) {
        surface.emplace(mesh, params.geometry, kLeashBox);
        for (std::uint64_t v = firstEdge; v < lastEdge; ++v)
            anchors.push_back(elements.position(std::uint32_t(v)));
        const auto& h = params.geometry.spacing;
        radius = params.boundaryShift * std::cbrt(std::abs(h[0] * h[1] * h[2]));
    }

    // What one node of a colour would do, judged against the state before its colour.
    struct Proposal
    {
        bool candidate = false;
        bool move = false;
        Vec3 to{};
    };
    struct Scratch
    {
        Star star;
        std::vector<SurfaceTriangle> fan;
    };
    tbb::enumerable_thread_specific<Scratch> scratch;
    const auto propose = [&](std::uint32_t v, Scratch& s, Proposal& p) {
        p.candidate = p.move = false;
        const bool onBoundary = v >= firstEdge;
        if (warningsAt[v] == 0 ||
            !movableStar(elements, stars, v, s.star, onBoundary ? &s.fan : nullptr))
            return;
        p.candidate = true;
        const Leash leash =
            onBoundary ? Leash(anchors[v - firstEdge], radius, params.geometry) : Leash();
        const std::optional<Vec3> to = betterPosition(elements, s.star, v, leash);
        if (!to) return;
        if (onBoundary) {
            const auto holdsV = [v](const SurfaceTriangle& t) {
                return t[0] == v || t[1] == v || t[2] == v;
            };
            const detail::SurfaceIndex::MovedNode moved{v, *to};
            if (surface->crosses(s.fan, holdsV, &moved)) return;
        }
        p.move = true;
        p.to = *to;
    };

    std::vector<std::uint32_t> active;  // a colour's nodes with a warning tet, in id order
    std::vector<Proposal> proposals;    // theirs; each slot written before it is read
    std::vector<std::uint8_t> changed(mesh.tetCount());
    std::vector<std::uint32_t> moved;
    for (int pass = 0; pass < params.passes; ++pass) {
        ++report.passes;
        std::uint64_t moves = 0;
        NodeRelaxReport* owned = scope ? &scope->passes.emplace_back() : nullptr;
        for (int c = 0; c < kNodeColours; ++c) {
            params.progress.checkCancel();
            const std::uint32_t* nodes = classes.nodes.data() + classes.first[std::size_t(c)];
            const std::size_t count =
                classes.first[std::size_t(c) + 1] - classes.first[std::size_t(c)];
            active.clear();
            std::copy_if(nodes, nodes + count, std::back_inserter(active),
                [&](std::uint32_t v) { return warningsAt[v] > 0; });
            // The stars this colour needs, found with those of every node that has a warning
            // tet now: a pass over the tets for all of them, a few times a pass.
            const auto unfoundStar = [&](std::uint32_t v) {
                return warningsAt[v] > 0 && !stars.found(v) && !stars.touchesOtherElements(v);
            };
            if (std::any_of(active.begin(), active.end(), unfoundStar)) {
                unfound.clear();
                for (std::uint32_t v = 0; v < last; ++v) {
                    if (unfoundStar(v)) unfound.push_back(v);
                }
                stars.find(unfound);
            }
            proposals.resize(active.size());
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, active.size(), 16),
                [&](const tbb::blocked_range<std::size_t>& r) {
                    Scratch& s = scratch.local();
                    for (std::size_t i = r.begin(); i != r.end(); ++i)
                        propose(active[i], s, proposals[i]);
                });
            // The colour's moves, in id order; then its tets' warning flags (its stars share no
            // tet), before the next colour looks at them.
            moved.clear();
            for (std::size_t i = 0; i < active.size(); ++i) {
                const std::uint32_t v = active[i];
                report.candidates += proposals[i].candidate;
                if (owned && scope->ownsNode(v)) {
                    owned->candidates += proposals[i].candidate;
                    owned->moves += proposals[i].move;
                    owned->boundaryMoves += proposals[i].move && v >= firstEdge;
                }
                if (!proposals[i].move) continue;
                elements.setPosition(v, proposals[i].to);
                moved.push_back(v);
                report.boundaryMoves += v >= firstEdge;
            }
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, moved.size(), 16),
                [&](const tbb::blocked_range<std::size_t>& r) {
                    for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const std::uint32_t v = moved[i];
                        for (const std::uint32_t* it = stars.begin(v); it != stars.end(v); ++it) {
                            const std::uint64_t e = *it;
                            const std::uint8_t was = warning[e - hexes];
                            flag(e);
                            changed[e - hexes] = was != warning[e - hexes];
                        }
                    }
                });
            // The counts of the changed tets' nodes, one node at a time (stars of one colour
            // share nodes, not tets).
            for (const std::uint32_t v : moved) {
                for (const std::uint32_t* e = stars.begin(v); e != stars.end(v); ++e) {
                    const std::uint64_t t = *e - hexes;
                    if (!changed[t]) continue;
                    changed[t] = 0;
                    for (int i = 0; i < 4; ++i) {
                        const std::uint32_t u = mesh.tets[4 * t + std::size_t(i)];
                        if (u < last)
                            warningsAt[u] = std::uint16_t(warningsAt[u] + (warning[t] ? 1 : -1));
                    }
                }
            }
            moves += moved.size();
        }
        report.moves += moves;
        if (moves == 0) break;
    }
    return report;
}

}  // namespace detail

NodeRelaxReport
relaxNodes(VolumeMesh& mesh, const NodeRelaxParams& params)
{
    return detail::relaxNodes(mesh, params, detail::latticeColours(mesh, params.geometry));
}

}  // namespace vdbmesh
