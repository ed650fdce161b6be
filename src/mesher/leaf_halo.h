// The one preamble of the mesher's leaf passes: a TBB range over the cell mask's leaves, one
// value accessor and one halo block per task, the leaf's halo loaded before the leaf is
// handed on, the cancel flag checked between leaves. Per leaf, the 10^3 voxel values from
// its origin (its own 8^3 plus the upper neighbours' layers) are copied into the halo at the
// start of each pass over it (the passes keep no per-leaf state between them), so each cell
// reads plain arrays; the 9^3 cell cases of the halo let a cell see its +x/+y/+z neighbour's
// case (transition faces).
#pragma once

#include "vdbmesh/mesher/inside_rule.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/util/vdb_trees.h"

#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>

namespace vdbmesh::detail {

using CellMaskManager = openvdb::tree::LeafManager<const openvdb::MaskTree>;
using FloatAccessor = openvdb::tree::ValueAccessor<const openvdb::FloatTree>;

struct LeafHalo
{
    // Halo width: leaf voxels 0..7 plus 8, 9 from the upper neighbours; the cells whose case a
    // leaf needs: its own 0..7 and the next one.
    static constexpr int H = 10;
    static constexpr int C = 9;

    openvdb::Coord origin;
    float value[H * H * H];
    std::uint8_t cellCase[C * C * C];

    static int v(int x, int y, int z) { return (x * H + y) * H + z; }
    static int c(int x, int y, int z) { return (x * C + y) * C + z; }

    void load(const FloatAccessor& acc, const openvdb::Coord& leafOrigin, double iso);

    unsigned caseAt(int x, int y, int z) const { return cellCase[c(x, y, z)]; }
    float at(int x, int y, int z) const { return value[v(x, y, z)]; }
};

// Local coordinates of leaf offset n (z fastest, as OpenVDB's leaf buffer).
inline void
localCoord(openvdb::Index n, int& x, int& y, int& z)
{
    x = int(n >> 6);
    y = int((n >> 3) & 7);
    z = int(n & 7);
}

/// What every leaf pass reads, and the test hook that sees its threads.
struct LeafPassInput
{
    const openvdb::FloatTree& values;
    const CellMaskManager& cells;
    double iso;
    Progress progress;
    /// Optional: receives one bit per TBB thread slot (index mod 64) that ran part of a pass,
    /// so that a test can prove that several threads took part.
    std::atomic<std::uint64_t>* threadSlotsSeen = nullptr;
    /// Leaves whose origin is at or above this z own their corner and edge nodes only, no
    /// cells: a slab's layer above its last one, whose nodes its top cells use (slab_mesh.h).
    int elementZEnd = std::numeric_limits<int>::max();

    bool nodesOnly(const openvdb::Coord& leafOrigin) const { return leafOrigin.z() >= elementZEnd; }
};

/// @brief Calls `leafFn(halo, leafIndex, taskState)` for every leaf of the cell mask, in
/// parallel; `makeTaskState()` makes what a task keeps beside its halo (accessors).
template<typename MakeTaskState, typename LeafFn>
void
forEachLeafHalo(const LeafPassInput& in, MakeTaskState makeTaskState, LeafFn leafFn)
{
    tbb::parallel_for(in.cells.leafRange(), [&](const auto& range) {
        if (in.threadSlotsSeen) {
            const int slot = tbb::this_task_arena::current_thread_index();
            in.threadSlotsSeen->fetch_or(std::uint64_t(1) << (unsigned(slot) & 63u));
        }
        FloatAccessor acc(in.values);
        auto state = makeTaskState();
        auto halo = std::make_unique<LeafHalo>();
        for (auto it = range.begin(); it && !in.progress.cancelled(); ++it) {
            halo->load(acc, it->origin(), in.iso);
            leafFn(*halo, it.pos(), state);
        }
    });
}

}  // namespace vdbmesh::detail
