// Candidates, passes and clean-up of the warp; the move and its checks are warp_merge.cpp's.
#include "vdbmesh/improve/corner_warp.h"

#include "improve/coloured_passes.h"
#include "improve/node_colours.h"
#include "improve/surface_index.h"
#include "improve/warp_merge.h"

#include "vdbmesh/mesher/lattice_edge.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>
#include <vector>

namespace vdbmesh {

namespace {

using detail::kRemovedElement;

// One end of the lattice edge of an edge node: the node lies `fraction` of the edge from it.
struct EdgeEnd
{
    std::uint64_t point;
    double fraction;
    std::uint32_t node;

    friend bool operator<(const EdgeEnd& a, const EdgeEnd& b)
    {
        if (a.point != b.point) return a.point < b.point;
        if (a.fraction != b.fraction) return a.fraction < b.fraction;
        return a.node < b.node;
    }
};

// Both ends of every edge node's lattice edge, by lattice point, nearest node first.
std::vector<EdgeEnd>
edgeEnds(const detail::MeshElements& elements, const ScanGeometry& geometry)
{
    const VolumeMesh& mesh = elements.mesh();
    std::vector<EdgeEnd> ends;
    ends.reserve(2 * mesh.edgeNodes);
    for (std::uint64_t v = mesh.cornerNodes; v < mesh.cornerNodes + mesh.edgeNodes; ++v) {
        const LatticeEdge edge = latticeEdgeOf(geometry, elements.position(std::uint32_t(v)));
        ends.push_back({edge.lowerKey(), edge.fraction, std::uint32_t(v)});
        ends.push_back({edge.upperKey(), 1.0 - edge.fraction, std::uint32_t(v)});
    }
    std::sort(ends.begin(), ends.end());
    return ends;
}

// Corner nodes by lattice point.
std::vector<std::pair<std::uint64_t, std::uint32_t>>
cornerPoints(const detail::MeshElements& elements, const ScanGeometry& geometry)
{
    std::vector<std::pair<std::uint64_t, std::uint32_t>> points(elements.mesh().cornerNodes);
    for (std::uint32_t v = 0; v < points.size(); ++v)
        points[v] = {latticePointKeyOf(geometry, elements.position(v)), v};
    std::sort(points.begin(), points.end());
    return points;
}

// A lattice point with an edge node closer than alpha: ends[begin, end) are its edges' nodes.
struct Candidate
{
    double fraction;
    std::uint64_t point;
    std::size_t begin, end;

    bool operator<(const Candidate& o) const
    {
        return fraction != o.fraction ? fraction < o.fraction : point < o.point;
    }
};

// Drops the emptied tets and the merged nodes, keeping the order of the rest.
void
compact(VolumeMesh& mesh, const std::vector<bool>& removedNode, std::vector<std::uint8_t>* colours)
{
    const std::uint64_t hexes = mesh.hexCount(), tets = mesh.tetCount();
    const bool labelled = !mesh.elementLabel.empty();
    std::vector<std::int32_t> labels;
    if (labelled)
        labels.assign(mesh.elementLabel.begin(), mesh.elementLabel.begin() + std::ptrdiff_t(hexes));
    std::size_t kept = 0, layer = 0;
    for (std::uint64_t t = 0; t < tets; ++t) {
        // Layer ends move down with the tets removed below them (VolumeMesh::layerEnds).
        for (; layer < mesh.layerEnds.size() && mesh.layerEnds[layer].tets == t; ++layer)
            mesh.layerEnds[layer].tets = kept;
        if (mesh.tets[4 * t] == kRemovedElement) continue;
        std::copy_n(&mesh.tets[4 * t], 4, &mesh.tets[4 * kept]);
        mesh.tetCase[kept] = mesh.tetCase[t];
        if (labelled) labels.push_back(mesh.elementLabel[hexes + t]);
        ++kept;
    }
    for (; layer < mesh.layerEnds.size(); ++layer) mesh.layerEnds[layer].tets = kept;
    mesh.tets.resize(4 * kept);
    mesh.tetCase.resize(kept);
    if (labelled) {
        labels.insert(labels.end(), mesh.elementLabel.begin() + std::ptrdiff_t(hexes + tets),
            mesh.elementLabel.end());
        mesh.elementLabel = std::move(labels);
    }

    constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> newId(mesh.nodeCount());
    std::uint32_t next = 0;
    std::uint64_t removedCorners = 0, removedEdges = 0;
    for (std::uint64_t v = 0; v < mesh.nodeCount(); ++v) {
        if (removedNode[v]) {
            newId[v] = kGone;
            ++(v < mesh.cornerNodes ? removedCorners : removedEdges);
            continue;
        }
        std::copy_n(&mesh.nodes[3 * v], 3, &mesh.nodes[3 * std::size_t(next)]);
        if (colours) (*colours)[next] = (*colours)[v];
        newId[v] = next++;
    }
    mesh.nodes.resize(3 * std::size_t(next));
    if (colours) colours->resize(next);
    for (auto* ids : {&mesh.hexes, &mesh.tets, &mesh.pyramids}) {
        for (std::uint32_t& v : *ids) v = newId[v];
    }
    mesh.cornerNodes -= removedCorners;
    mesh.edgeNodes -= removedEdges;
}

// How much of a candidate's other edge nodes a move takes along, tried in this order: all of
// them first (isosurface stuffing's warp), then ever fewer, down to none.
constexpr double kAbsorbLevels[] = {1.0, 0.75, 0.5, 0.35, 0.2, 0.0};

// One pass over the candidates, nearest node first (then by lattice point); returns the moves.
// With `colours`, a target takes its lattice point's colour (coloured_passes.h, node_colours.h).
std::uint64_t
warpPass(VolumeMesh& mesh, const CornerWarpParams& params, CornerWarpReport& report,
    std::vector<std::uint8_t>* colours, std::unordered_set<std::uint64_t>* colouredPoints)
{
    detail::MeshElements elements(mesh);
    const std::vector<EdgeEnd> ends = edgeEnds(elements, params.geometry);
    const auto corners = cornerPoints(elements, params.geometry);
    const detail::NodeElements stars(elements);
    detail::SurfaceIndex surface(mesh, params.geometry);
    detail::SurfaceIndex::Marks marks;

    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < ends.size();) {
        std::size_t j = i + 1;
        while (j < ends.size() && ends[j].point == ends[i].point) ++j;
        if (ends[i].fraction < params.alpha)
            candidates.push_back({ends[i].fraction, ends[i].point, i, j});
        i = j;
    }
    std::sort(candidates.begin(), candidates.end());

    // A node merged or merged into is left alone for the rest of the pass (see NodeElements).
    std::vector<bool> touched(mesh.nodeCount(), false), removed(mesh.nodeCount(), false);
    std::vector<std::uint32_t> merged;
    std::uint64_t moves = 0;
    for (const Candidate& cand : candidates) {
        const auto corner = std::lower_bound(
            corners.begin(), corners.end(), std::make_pair(cand.point, std::uint32_t(0)));
        const bool inside = corner != corners.end() && corner->first == cand.point;
        bool done = false;
        for (const double absorb : kAbsorbLevels) {
            // Any edge node of the point closer than alpha may be the one the others join.
            for (std::size_t t = cand.begin;
                 t < cand.end && ends[t].fraction < params.alpha && !done; ++t) {
                const std::uint32_t target = ends[t].node;
                merged.clear();
                if (inside) merged.push_back(corner->second);
                for (std::size_t k = cand.begin; k < cand.end; ++k) {
                    if (k != t && ends[k].fraction < absorb) merged.push_back(ends[k].node);
                }
                const auto isTouched = [&](std::uint32_t v) { return bool(touched[v]); };
                if (isTouched(target) || std::any_of(merged.begin(), merged.end(), isTouched))
                    break;  // try taking fewer
                if (merged.empty() ||
                    !detail::tryMerge(elements, stars, surface, marks, removed, merged, target))
                    continue;
                touched[target] = true;
                if (colours && (*colours)[target] != detail::kFixedNode) {
                    // A point lends its colour once: a second target there would share tets
                    // with the first.
                    (*colours)[target] = colouredPoints->insert(cand.point).second
                        ? detail::mergedNodeColour(cand.point, *colours, merged, inside)
                        : detail::kFixedNode;
                }
                for (std::uint32_t m : merged) touched[m] = removed[m] = true;
                ++moves;
                done = true;
            }
            if (done) break;
        }
    }
    const std::uint64_t tetsBefore = mesh.tetCount();
    compact(mesh, removed, colours);
    report.candidates += candidates.size();
    report.moves += moves;
    report.removedTets += tetsBefore - mesh.tetCount();
    return moves;
}

}  // namespace

void
checkWarpAlpha(double alpha)
{
    if (!(alpha >= 0.0 && alpha <= kMaxWarpAlpha)) {
        throw ParameterError(
            "improve.warpAlpha", parameterValue(alpha), "{improve.warpAlpha} must be in [0, 0.5]");
    }
}

namespace {

CornerWarpReport
warpCorners(VolumeMesh& mesh, const CornerWarpParams& params, std::vector<std::uint8_t>* colours)
{
    checkWarpAlpha(params.alpha);
    if (mesh.quadratic()) throw std::invalid_argument("cannot warp a quadratic mesh");
    CornerWarpReport report;
    std::unordered_set<std::uint64_t> colouredPoints;  // lattice points a target took the colour of
    for (int pass = 0; params.alpha > 0.0 && pass < kWarpPasses; ++pass) {
        ++report.passes;
        if (warpPass(mesh, params, report, colours, &colouredPoints) == 0) break;
    }
    return report;
}

}  // namespace

CornerWarpReport
warpCornersOntoSurface(VolumeMesh& mesh, const CornerWarpParams& params)
{
    return warpCorners(mesh, params, nullptr);
}

CornerWarpReport
detail::warpCornersOntoSurface(
    VolumeMesh& mesh, const CornerWarpParams& params, std::vector<std::uint8_t>& colours)
{
    return warpCorners(mesh, params, &colours);
}

}  // namespace vdbmesh
