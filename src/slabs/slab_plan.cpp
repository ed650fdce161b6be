#include "slabs/slab_plan.h"

#include <stdexcept>

namespace vdbmesh::detail {

std::vector<Slab>
planSlabs(const std::vector<LeafLayer>& layers, int count)
{
    if (layers.empty() || count < 1) throw std::invalid_argument("planSlabs: no layers or slabs");
    std::uint64_t total = 0;
    for (const LeafLayer& l : layers) total += l.elements;
    std::vector<Slab> slabs;
    std::uint64_t sofar = 0;
    int begin = layers.front().z;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        sofar += layers[i].elements;
        const bool last = i + 1 == layers.size();
        // Cut after this layer once the slabs so far hold their share (no overflow: fewer
        // than 2^31 elements, checked before, times at most kMaxSlabs slabs).
        const std::uint64_t due = total * std::uint64_t(slabs.size() + 1);
        if (last || sofar * std::uint64_t(count) >= due) {
            const int end = last ? layers[i].z + 8 : layers[i + 1].z;
            if (last || int(slabs.size()) + 1 < count) {
                slabs.push_back({begin, end});
                begin = end;
            }
        }
    }
    return slabs;
}

int
ghostCells(int relaxPasses)
{
    constexpr int kCellsPerPass = 8, kAtTheCut = 2;
    return kCellsPerPass * relaxPasses + kAtTheCut;
}

}  // namespace vdbmesh::detail
