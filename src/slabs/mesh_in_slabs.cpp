// meshInSlabs (mesh_in_slabs.h): the global counts, the slab plan, then each slab meshed,
// improved and its owned part moved into the mesh at the unsliced ids.
#include "vdbmesh/slabs/mesh_in_slabs.h"

#include "mesher/slab_order.h"
#include "slabs/slab_mesh.h"
#include "slabs/slab_parts.h"

#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/id_limit.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/util/errors.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace vdbmesh {

namespace {

using detail::SlabMesh;
using detail::SpilledPart;
using detail::SpillFile;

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

// The elements a slab owns: the ranges of each kind in its mesh's layers that it owns.
std::pair<ElementCounts, ElementCounts>
ownedElements(const SlabMesh& s)
{
    const auto endOf = [&](std::size_t layer) {
        return layer ? s.mesh.layerEnds[layer - 1] : ElementCounts{};
    };
    return {endOf(s.firstOwnedLayer), endOf(s.firstLayerAbove)};
}

QualityTally::NodeRanges
ownedNodes(const SlabMesh& s)
{
    return {{s.scope.cornerBegin, s.scope.cornerEnd}, {s.scope.edgeBegin, s.scope.edgeEnd},
        {s.centreBegin, s.centreEnd}};
}

// The boundary faces of a slab's owned elements (its mesh's, in which every owned element's
// neighbours are as in the whole mesh), appended to `hexFaces` and `tetFaces` with the whole
// mesh's hex and tet indices: [first, last) are the owned ones, `at` where they start there.
void
addBoundaryFaces(const SlabMesh& s, const ElementCounts& first, const ElementCounts& last,
    const ElementCounts& at, std::vector<ElementFace>& hexFaces, std::vector<ElementFace>& tetFaces)
{
    const std::uint64_t hexes = s.mesh.hexCount();
    for (const ElementFace& f : boundaryFaces(s.mesh)) {
        if (f.element < hexes) {
            if (f.element >= first.hexes && f.element < last.hexes)
                hexFaces.push_back({std::uint32_t(at.hexes + f.element - first.hexes), f.face});
        } else if (f.element - hexes >= first.tets && f.element - hexes < last.tets) {
            tetFaces.push_back({std::uint32_t(at.tets + f.element - hexes - first.tets), f.face});
        }
    }
}

// The owned part of a slab's improved mesh, renumbered in place, into `spill`; `at` advances
// past its nodes.
SpilledPart
spillOwned(SlabMesh& s, SpillFile& spill, const VolumeMesh& whole, Fill& at)
{
    VolumeMesh& m = s.mesh;
    const detail::SlabScope& o = s.scope;
    const IdShift shift{m.cornerNodes, m.edgeNodes,
        std::int64_t(at.corners) - std::int64_t(o.cornerBegin),
        std::int64_t(whole.cornerNodes + at.edges) - std::int64_t(o.edgeBegin),
        std::int64_t(whole.cornerNodes + whole.edgeNodes + at.centres) -
            std::int64_t(s.centreBegin)};
    SpilledPart part;
    part.nodes[0] =
        spill.write(m.nodes.data() + 3 * o.cornerBegin, 3 * (o.cornerEnd - o.cornerBegin));
    part.nodes[1] = spill.write(m.nodes.data() + 3 * o.edgeBegin, 3 * (o.edgeEnd - o.edgeBegin));
    part.nodes[2] =
        spill.write(m.nodes.data() + 3 * s.centreBegin, 3 * (s.centreEnd - s.centreBegin));
    at.corners += o.cornerEnd - o.cornerBegin;
    at.edges += o.edgeEnd - o.edgeBegin;
    at.centres += s.centreEnd - s.centreBegin;

    const auto [first, last] = ownedElements(s);
    const auto spillElements = [&](std::vector<std::uint32_t>& ids, std::uint64_t size,
                                   std::uint64_t begin, std::uint64_t end) {
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(size * begin, size * end),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t i = r.begin(); i != r.end(); ++i) ids[i] = shift(ids[i]);
            });
        return spill.write(ids.data() + size * begin, size * (end - begin));
    };
    part.elements[0] = spillElements(m.hexes, 8, first.hexes, last.hexes);
    part.elements[1] = spillElements(m.tets, 4, first.tets, last.tets);
    part.elements[2] = spillElements(m.pyramids, 5, first.pyramids, last.pyramids);
    part.cases[0] = spill.write(m.hexCase.data() + first.hexes, last.hexes - first.hexes);
    part.cases[1] = spill.write(m.tetCase.data() + first.tets, last.tets - first.tets);
    part.cases[2] =
        spill.write(m.pyramidCase.data() + first.pyramids, last.pyramids - first.pyramids);
    for (std::size_t l = s.firstOwnedLayer; l < s.firstLayerAbove; ++l) {
        const ElementCounts& e = m.layerEnds[l];
        part.layerEnds.push_back(
            {e.hexes - first.hexes, e.tets - first.tets, e.pyramids - first.pyramids});
    }
    return part;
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
    const std::string& spillDirectory, int ghostLayers, const SlabSummaries& summaries)
{
    SlabbedMesh result =
        meshSlabs(scan, params, improve, slabs, spillDirectory, ghostLayers, summaries);
    if (result.parts) result.mesh = result.parts->assemble();
    result.parts.reset();
    return result;
}

SlabbedMesh
meshSlabs(const Scan& scan, const MeshParams& params, const ImproveParams& improve, int slabs,
    const std::string& spillDirectory, int ghostLayers, const SlabSummaries& summaries)
{
    detail::requireMeshable(scan, params);
    checkImproveParams(improve, params.mode);
    checkSlabs(slabs);
    if (params.mode == ElementMode::VOXEL)
        throw std::invalid_argument("meshInSlabs: not in voxel mode");

    const openvdb::MaskTree::Ptr cellMask = detail::cellMaskOf(scan, params);
    const detail::CaseInfos cases = detail::caseInfos(params.mode);
    SlabbedMesh result;
    VolumeMesh& whole = result.mesh;
    std::map<int, detail::LeafCounts> byLayer;
    MeshCounts wholeCounts;
    {
        const detail::CellMaskManager cells(*cellMask);
        const detail::LeafPassInput in{
            scan.grid->tree(), cells, params.iso, params.progress, nullptr};
        params.progress.start(Stage::CLASSIFY);
        const std::vector<detail::LeafCounts> counts =
            detail::classifyCells(in, params.mode, cases);
        const std::vector<openvdb::Coord> origins = detail::leafOrigins(cells);
        const detail::IdRanges ranges = detail::idRanges(counts, origins);
        const detail::LeafCounts& total = ranges.total;
        requireIdsWithin(ranges.nodes(), total.hexes + total.tets + total.pyramids, params.idLimit);
        for (std::size_t i = 0; i < counts.size(); ++i) byLayer[origins[i].z()] += counts[i];
        wholeCounts = {ranges.nodes(), total.edges, total.hexes, total.tets, total.pyramids};
        whole.cornerNodes = total.corners;
        whole.edgeNodes = total.edges;
        whole.centreNodes = total.centres;
        whole.transitionFaces = total.transitions;
    }
    if (byLayer.empty()) return result;
    std::vector<detail::LeafLayer> layers;
    for (const auto& [z, c] : byLayer) layers.push_back({z, c.hexes + c.tets + c.pyramids});

    const int passes = improve.passes(params.mode);
    const int ghost = ghostLayers >= 0 ? 8 * ghostLayers : detail::ghostCells(passes);
    result.ghostCells = 8 * ((ghost + 7) / 8);
    // The estimate of a run in `count` slabs: its largest slab with ghosts, then the whole mesh.
    const std::uint64_t gridBytes = scan.grid->memUsage();
    const auto estimateIn = [&](const std::vector<detail::Slab>& plan) {
        MeshCounts largest;
        for (const detail::Slab& slab : plan) {
            MeshCounts c;
            for (const auto& [z, n] : byLayer) {
                const bool cells =
                    z >= slab.zBegin - result.ghostCells && z < slab.zEnd + result.ghostCells;
                if (!cells && z != slab.zEnd + result.ghostCells) continue;
                c.nodes += n.corners + n.edges + (cells ? n.centres : 0);
                c.edgeNodes += n.edges;
                if (!cells) continue;
                c.hexes += n.hexes;
                c.tets += n.tets;
                c.pyramids += n.pyramids;
            }
            if (c.hexes + c.tets + c.pyramids > largest.hexes + largest.tets + largest.pyramids)
                largest = c;
        }
        return estimateSlabbedRunBytes(wholeCounts, largest, gridBytes, params.memoryPlan);
    };
    std::vector<detail::Slab> plan;
    const std::uint64_t limit = params.maxMemoryBytes;
    if (slabs > 0) {
        plan = detail::planSlabs(layers, slabs);
        result.estimateBytes = estimateIn(plan);
        if (limit && result.estimateBytes > limit) {
            throw MemoryLimitError(memoryLimitMessage(wholeCounts, result.estimateBytes, limit) +
                    " in " + std::to_string(plan.size()) + " slabs",
                result.estimateBytes, limit);
        }
    } else {
        // As few slabs as fit: doubling from 2 while the slabs get smaller.
        for (int count = 2;; count *= 2) {
            plan = detail::planSlabs(layers, count);
            result.estimateBytes = estimateIn(plan);
            if (!limit || result.estimateBytes <= limit) break;
            if (int(plan.size()) < count || count >= kMaxSlabs) {
                throw MemoryLimitError(
                    memoryLimitMessage(wholeCounts, result.estimateBytes, limit) + ", even in " +
                        std::to_string(plan.size()) + " slabs",
                    result.estimateBytes, limit);
            }
        }
    }
    result.slabs = int(plan.size());
    // Each slab's finished part waits on disk while the next is meshed: the mesh is put
    // together when the last slab's is freed.
    result.parts = std::make_shared<SlabParts>(spillDirectory);
    SpillFile& spill = result.parts->spill;
    std::vector<SpilledPart>& parts = result.parts->parts;
    Fill at;
    std::vector<std::vector<NodeRelaxReport>> relaxPasses;
    std::int64_t transitionChange = 0;
    std::optional<QualityTally> quality;
    if (summaries.quality) quality.emplace(summaries.quadratic);
    std::vector<ElementFace> hexFaces, tetFaces;
    ElementCounts owned;  // the slabs' so far
    for (const detail::Slab& slab : plan) {
        params.progress.checkCancel();
        SlabMesh s = detail::meshSlab(scan, params, *cellMask, cases, slab, ghost);
        detail::improveSlab(s.mesh, scan.geometry, params.mode, improve, params.progress, s.scope);
        const auto [first, last] = ownedElements(s);
        if (quality) {
            params.progress.start(Stage::QUALITY);
            quality->add(s.mesh, first, last, ownedNodes(s));
        }
        if (summaries.boundaryFaces) {
            params.progress.start(Stage::FE_MODEL);
            addBoundaryFaces(s, first, last, owned, hexFaces, tetFaces);
        }
        owned.hexes += last.hexes - first.hexes;
        owned.tets += last.tets - first.tets;
        parts.push_back(spillOwned(s, spill, whole, at));
        result.improved.relax.splitHexes += s.scope.splitHexes;
        transitionChange += s.scope.transitionChange;
        relaxPasses.push_back(std::move(s.scope.passes));
    }
    if (quality) result.quality = quality->result();
    if (summaries.boundaryFaces) {
        for (ElementFace& f : tetFaces) f.element += std::uint32_t(owned.hexes);
        hexFaces.insert(hexFaces.end(), tetFaces.begin(), tetFaces.end());
        result.boundaryFaces = std::move(hexFaces);
    }
    whole.transitionFaces = std::uint64_t(std::int64_t(whole.transitionFaces) + transitionChange);
    result.parts->cornerNodes = whole.cornerNodes;
    result.parts->edgeNodes = whole.edgeNodes;
    result.parts->centreNodes = whole.centreNodes;
    result.parts->transitionFaces = whole.transitionFaces;
    const NodeRelaxReport counted = relaxCounts(relaxPasses, passes);
    result.improved.relax.passes = counted.passes;
    result.improved.relax.candidates = counted.candidates;
    result.improved.relax.moves = counted.moves;
    result.improved.relax.boundaryMoves = counted.boundaryMoves;
    return result;
}

}  // namespace vdbmesh
