// meshInSlabs (mesh_in_slabs.h): the global counts, the slab plan, then each slab meshed,
// improved and its owned part moved into the mesh at the unsliced ids.
#include "vdbmesh/slabs/mesh_in_slabs.h"

#include "mesher/slab_order.h"
#include "slabs/slab_mesh.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace vdbmesh {

namespace {

using detail::SlabMesh;

// Where the slabs so far put their owned nodes and elements in the whole mesh.
struct Fill
{
    std::uint64_t corners = 0, edges = 0, centres = 0;
};

// A slab-mesh id to the whole mesh's: each group is shifted by where the slab's owned part of
// it starts in each, which holds for the ghost nodes above too (their layers follow on).
struct IdShift
{
    std::uint64_t corners, edges;  // the slab mesh's group sizes
    std::int64_t corner, edge, centre;

    std::uint32_t operator()(std::uint32_t v) const
    {
        const std::int64_t d = v < corners ? corner : v < corners + edges ? edge : centre;
        return std::uint32_t(std::int64_t(v) + d);
    }
};

template<typename T>
void
append(std::vector<T>& to, const std::vector<T>& from, std::uint64_t begin, std::uint64_t end)
{
    to.insert(to.end(), from.begin() + std::ptrdiff_t(begin), from.begin() + std::ptrdiff_t(end));
}

// The owned part of a slab's improved mesh into `whole`; `at` advances past it.
void
moveOwned(const SlabMesh& s, VolumeMesh& whole, Fill& at)
{
    const VolumeMesh& m = s.mesh;
    const detail::SlabScope& o = s.scope;
    const IdShift shift{m.cornerNodes, m.edgeNodes,
        std::int64_t(at.corners) - std::int64_t(o.cornerBegin),
        std::int64_t(whole.cornerNodes + at.edges) - std::int64_t(o.edgeBegin),
        std::int64_t(whole.cornerNodes + whole.edgeNodes + at.centres) -
            std::int64_t(s.centreBegin)};
    const auto copyNodes = [&](std::uint64_t begin, std::uint64_t end) {
        if (begin == end) return;
        std::copy(m.nodes.begin() + std::ptrdiff_t(3 * begin),
            m.nodes.begin() + std::ptrdiff_t(3 * end),
            whole.nodes.begin() + std::ptrdiff_t(3 * shift(std::uint32_t(begin))));
    };
    copyNodes(o.cornerBegin, o.cornerEnd);
    copyNodes(o.edgeBegin, o.edgeEnd);
    copyNodes(s.centreBegin, s.centreEnd);
    at.corners += o.cornerEnd - o.cornerBegin;
    at.edges += o.edgeEnd - o.edgeBegin;
    at.centres += s.centreEnd - s.centreBegin;

    const auto endOf = [&](std::size_t layer) {
        return layer ? m.layerEnds[layer - 1] : ElementCounts{};
    };
    const ElementCounts first = endOf(s.firstOwnedLayer), last = endOf(s.firstLayerAbove);
    const ElementCounts before{whole.hexCount(), whole.tetCount(), whole.pyramidCount()};
    const auto appendElements = [&](std::vector<std::uint32_t>& to,
                                    const std::vector<std::uint32_t>& from, std::uint64_t size,
                                    std::uint64_t begin, std::uint64_t end) {
        const std::size_t was = to.size();
        append(to, from, size * begin, size * end);
        for (std::size_t i = was; i < to.size(); ++i) to[i] = shift(to[i]);
    };
    appendElements(whole.hexes, m.hexes, 8, first.hexes, last.hexes);
    appendElements(whole.tets, m.tets, 4, first.tets, last.tets);
    appendElements(whole.pyramids, m.pyramids, 5, first.pyramids, last.pyramids);
    append(whole.hexCase, m.hexCase, first.hexes, last.hexes);
    append(whole.tetCase, m.tetCase, first.tets, last.tets);
    append(whole.pyramidCase, m.pyramidCase, first.pyramids, last.pyramids);
    for (std::size_t l = s.firstOwnedLayer; l < s.firstLayerAbove; ++l) {
        const ElementCounts& e = m.layerEnds[l];
        whole.layerEnds.push_back({before.hexes + e.hexes - first.hexes,
            before.tets + e.tets - first.tets, before.pyramids + e.pyramids - first.pyramids});
    }
}

// The slabs' relaxation counts as the unsliced run counts them: its passes end after the
// first whose moves add up to none; a slab whose own run ended sooner has stood still since,
// so its last pass repeats (its candidates are those of a pass that moves none of them).
NodeRelaxReport
relaxCounts(const std::vector<std::vector<NodeRelaxReport>>& slabs, int passes)
{
    NodeRelaxReport total;
    for (int p = 0; p < passes; ++p) {
        NodeRelaxReport pass;
        for (const auto& s : slabs) {
            if (s.empty()) continue;
            const NodeRelaxReport& r = s[std::min(std::size_t(p), s.size() - 1)];
            const bool stood = std::size_t(p) >= s.size();
            pass.candidates += r.candidates;
            pass.moves += stood ? 0 : r.moves;
            pass.boundaryMoves += stood ? 0 : r.boundaryMoves;
        }
        total.passes += 1;
        total.candidates += pass.candidates;
        total.moves += pass.moves;
        total.boundaryMoves += pass.boundaryMoves;
        if (pass.moves == 0) break;
    }
    return total;
}

}  // namespace

void
checkSlabs(int slabs)
{
    if (slabs < 0 || slabs > kMaxSlabs) {
        throw ParameterError("mesh.slabs", std::to_string(slabs),
            "{mesh.slabs} must be in [0, " + std::to_string(kMaxSlabs) + "]");
    }
}

SlabbedMesh
meshInSlabs(const Scan& scan, const MeshParams& params, const ImproveParams& improve, int slabs,
    int ghostLayers)
{
    detail::requireMeshable(scan, params);
    checkImproveParams(improve, params.mode);
    checkSlabs(slabs);
    if (slabs < 1 || params.mode == ElementMode::VOXEL)
        throw std::invalid_argument("meshInSlabs: at least one slab, and not in voxel mode");

    const openvdb::MaskTree::Ptr cellMask = detail::cellMaskOf(scan, params);
    const detail::CaseInfos cases = detail::caseInfos(params.mode);
    SlabbedMesh result;
    VolumeMesh& whole = result.mesh;
    std::vector<detail::LeafLayer> layers;
    {
        const detail::CellMaskManager cells(*cellMask);
        const detail::LeafPassInput in{
            scan.grid->tree(), cells, params.iso, params.progress, nullptr};
        params.progress.start(Stage::CLASSIFY);
        const std::vector<detail::LeafCounts> counts =
            detail::classifyCells(in, params.mode, cases);
        const std::vector<openvdb::Coord> origins = detail::leafOrigins(cells);
        const detail::IdRanges ranges = detail::idRanges(counts, origins);
        detail::requireMeshFits(ranges, scan, params);
        std::map<int, std::uint64_t> elementsAt;
        for (std::size_t i = 0; i < counts.size(); ++i)
            elementsAt[origins[i].z()] += counts[i].hexes + counts[i].tets + counts[i].pyramids;
        for (const auto& [z, elements] : elementsAt) layers.push_back({z, elements});
        whole.cornerNodes = ranges.total.corners;
        whole.edgeNodes = ranges.total.edges;
        whole.centreNodes = ranges.total.centres;
        whole.transitionFaces = ranges.total.transitions;
        whole.nodes.resize(3 * ranges.nodes());
        whole.hexes.reserve(8 * ranges.total.hexes);
        whole.tets.reserve(4 * ranges.total.tets);
        whole.pyramids.reserve(5 * ranges.total.pyramids);
    }
    if (layers.empty()) return result;

    const int passes = improve.passes(params.mode);
    const std::vector<detail::Slab> plan = detail::planSlabs(layers, slabs);
    result.slabs = int(plan.size());
    const int ghost = ghostLayers >= 0 ? 8 * ghostLayers : detail::ghostCells(passes);
    result.ghostCells = 8 * ((ghost + 7) / 8);
    Fill at;
    std::vector<std::vector<NodeRelaxReport>> relaxPasses;
    std::int64_t transitionChange = 0;
    for (const detail::Slab& slab : plan) {
        params.progress.checkCancel();
        SlabMesh s = detail::meshSlab(scan, params, *cellMask, cases, slab, ghost);
        detail::improveSlab(s.mesh, scan.geometry, params.mode, improve, params.progress, s.scope);
        moveOwned(s, whole, at);
        result.improved.relax.splitHexes += s.scope.splitHexes;
        transitionChange += s.scope.transitionChange;
        relaxPasses.push_back(std::move(s.scope.passes));
    }
    whole.transitionFaces = std::uint64_t(std::int64_t(whole.transitionFaces) + transitionChange);
    const NodeRelaxReport counted = relaxCounts(relaxPasses, passes);
    result.improved.relax.passes = counted.passes;
    result.improved.relax.candidates = counted.candidates;
    result.improved.relax.moves = counted.moves;
    result.improved.relax.boundaryMoves = counted.boundaryMoves;
    return result;
}

}  // namespace vdbmesh
