#include "mesher/slab_order.h"

#include <algorithm>
#include <numeric>

namespace vdbmesh::detail {

std::vector<std::size_t>
slabMajorOrder(const std::vector<openvdb::Coord>& origins)
{
    std::vector<std::size_t> order(origins.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    // Leaf origins are distinct, so the order is total and a plain sort is deterministic.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const openvdb::Coord &p = origins[a], &q = origins[b];
        if (p.z() != q.z()) return p.z() < q.z();
        if (p.y() != q.y()) return p.y() < q.y();
        return p.x() < q.x();
    });
    return order;
}

}  // namespace vdbmesh::detail
