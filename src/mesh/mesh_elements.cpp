#include "mesh/mesh_elements.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>

namespace vdbmesh::detail {

NodeElements::NodeElements(const MeshElements& mesh) : first(mesh.mesh().nodeCount() + 1, 0)
{
    // Counted and filled on the threads, then each row sorted: the rows hold their elements
    // in rising order, as one pass in element order would leave them.
    const std::uint64_t count = mesh.count();
    std::vector<std::atomic<std::uint64_t>> next(first.size());
    const auto eachElement = [&](auto&& fn) {
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, count),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t e = r.begin(); e != r.end(); ++e) {
                    for (int i = 0; i < mesh.size(e); ++i) fn(e, mesh.nodes(e)[i]);
                }
            });
    };
    eachElement([&](std::uint64_t, std::uint32_t v) {
        next[v + 1].fetch_add(1, std::memory_order_relaxed);
    });
    for (std::size_t v = 0; v + 1 < first.size(); ++v) {
        first[v + 1] = first[v] + next[v + 1].load(std::memory_order_relaxed);
        next[v].store(first[v], std::memory_order_relaxed);
    }
    elements.resize(first.back());
    eachElement([&](std::uint64_t e, std::uint32_t v) {
        elements[next[v].fetch_add(1, std::memory_order_relaxed)] = e;
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, first.size() - 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t v = r.begin(); v != r.end(); ++v) {
                std::sort(elements.begin() + std::ptrdiff_t(first[v]),
                    elements.begin() + std::ptrdiff_t(first[v + 1]));
            }
        });
}

}  // namespace vdbmesh::detail
