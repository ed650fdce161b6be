#include "vdbmesh/mesher/mesh_memory_guard.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

namespace vdbmesh {

namespace {

// What one stage holds beside the mesh's arrays at its peak: bytes per tet, hex, boundary
// (edge) node and node, and a constant, fitted (non-negative least squares) to each stage's
// peak resident memory on eleven runs at 2 threads: the vertebra, spine and trabecular
// phantoms from 0.8 to 21 M elements, the L3 CT and the paper's phantom, tet and
// hex-pyramid-tet modes (docs/benchmarks.md, session 25). The counts are the mesher's, before
// the split turns hexes into tets; the boundary nodes stand for what grows with the surface
// (the split's hexes, the relaxation's candidates and triangles, the FE surface, the boundary
// faces the summary keeps).
struct StageCost
{
    double perTet, perHex, perEdgeNode, perNode, constantMiB;

    double bytes(const MeshCounts& c) const
    {
        return perTet * double(c.tets) + perHex * double(c.hexes) +
            perEdgeNode * double(c.edgeNodes) + perNode * double(c.nodes) +
            constantMiB * double(1 << 20);
    }
};

constexpr StageCost kMesher{0.3, 0.0, 40.3, 5.5, 4.8};  // the node ids' trees
constexpr StageCost kSplit{22.6, 3.3, 0.0, 0.0, 1.6};
constexpr StageCost kRelax{4.5, 8.6, 247.8, 0.0, 0.5};
constexpr StageCost kModel{1.3, 8.6, 132.3, 0.0, 13.7};  // the FE sets and surface
constexpr StageCost kQuality{7.8, 18.8, 201.0, 0.0, 1.8};
constexpr StageCost kWrite{5.9, 9.6, 90.2, 0.0, 23.9};
// Over the fit, and what the allocator keeps in its caches whatever the mesh: the measured
// peaks of meshes of a million elements or more then fall at 0.78 to 0.92 of the estimate
// (three inputs left out of the fit among them, several runs each), smaller ones lower.
constexpr double kMargin = 1.12;
constexpr double kAllocatorMiB = 16;

double
meshArrayBytes(const MeshCounts& c)
{
    return 24.0 * double(c.nodes) + 33.0 * double(c.hexes) + 17.0 * double(c.tets) +
        21.0 * double(c.pyramids);
}

// The stages after the improvement, on the whole mesh, less the released grid.
double
laterStagesBytes(const MeshCounts& c, std::uint64_t gridBytes, const MeshMemoryPlan& plan)
{
    // A quadratic mesh about doubles the arrays (a mid-edge node and its list entries for
    // every edge).
    const double after = (plan.order == 2 ? 2.0 : 1.0) * meshArrayBytes(c) - double(gridBytes);
    double peak = 0;
    if (plan.model) peak = std::max({peak, after + kModel.bytes(c), after + kWrite.bytes(c)});
    if (plan.quality) peak = std::max(peak, after + kQuality.bytes(c));
    return peak;
}

std::uint64_t
withMargin(double peak)
{
    return std::uint64_t(std::ceil(kMargin * peak + kAllocatorMiB * double(1 << 20)));
}

}  // namespace

std::uint64_t
estimateRunBytes(const MeshCounts& c, std::uint64_t gridBytes, const MeshMemoryPlan& plan)
{
    double peak = meshArrayBytes(c) + kMesher.bytes(c);
    // After the mesher the grid's memory is free again (the order-2 arrays counted from here,
    // as the fit was).
    const double after = (plan.order == 2 ? 2.0 : 1.0) * meshArrayBytes(c) - double(gridBytes);
    if (plan.improve) peak = std::max({peak, after + kSplit.bytes(c), after + kRelax.bytes(c)});
    return withMargin(std::max(peak, laterStagesBytes(c, gridBytes, plan)));
}

std::uint64_t
estimateSlabbedRunBytes(const MeshCounts& whole, const MeshCounts& slab, std::uint64_t gridBytes,
    const MeshMemoryPlan& plan)
{
    double loop = meshArrayBytes(slab) + kMesher.bytes(slab);
    if (plan.improve) {
        loop = std::max({loop, meshArrayBytes(slab) + kSplit.bytes(slab),
            meshArrayBytes(slab) + kRelax.bytes(slab)});
    }
    if (plan.wholeAfterSlabs) {
        const double peak = std::max(loop, meshArrayBytes(whole));  // read back, the grid held
        return withMargin(std::max(peak, laterStagesBytes(whole, gridBytes, plan)));
    }
    // The slabs' census and boundary faces, and what grows with the whole mesh from the first
    // slab on: its boundary faces (8 bytes each, about three an edge node), and after the slabs
    // the components' union-find (8 bytes a node) and one part read back (at most a slab's
    // arrays) beside a compressed writer's group of blocks.
    if (plan.quality) loop = std::max(loop, meshArrayBytes(slab) + kQuality.bytes(slab));
    const double faces = 24.0 * double(whole.edgeNodes);
    const double after = faces + 8.0 * double(whole.nodes) + meshArrayBytes(slab) +
        64.0 * double(1 << 20) - double(gridBytes);
    return withMargin(std::max(loop + faces, after));
}

std::string
roundedMiB(std::uint64_t bytes)
{
    return std::to_string((bytes + (1u << 20) - 1) >> 20);
}

std::string
memoryLimitMessage(const MeshCounts& counts, std::uint64_t need, std::uint64_t limit)
{
    auto mib = [](std::uint64_t b) { return roundedMiB(b) + " MiB"; };
    return "the mesh (" + std::to_string(counts.nodes) + " nodes, " +
        std::to_string(counts.hexes + counts.tets + counts.pyramids) +
        " elements) and the stages after it need about " + mib(need) + ", more than the limit of " +
        mib(limit) +
        " ({mesh.maxMemoryBytes}; raise it, raise {prepare.iso} or crop the scan with "
        "{prepare.roiIndex})";
}

void
requireMeshMemory(const MeshCounts& counts, std::uint64_t gridBytes, const MeshMemoryPlan& plan,
    std::uint64_t limit)
{
    if (limit == 0) return;
    const std::uint64_t need = estimateRunBytes(counts, gridBytes, plan);
    if (need <= limit) return;
    throw MemoryLimitError(memoryLimitMessage(counts, need, limit), need, limit);
}

}  // namespace vdbmesh
