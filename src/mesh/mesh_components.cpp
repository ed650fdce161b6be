#include "vdbmesh/mesh/mesh_components.h"

#include <algorithm>
#include <functional>
#include <numeric>

namespace vdbmesh {

std::vector<std::uint64_t>
componentSizes(const VolumeMesh& mesh)
{
    std::vector<std::uint32_t> parent(mesh.nodeCount());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    auto joinAll = [&](const std::vector<std::uint32_t>& conn, int n) {
        for (std::size_t e = 0; e < conn.size(); e += std::size_t(n)) {
            const std::uint32_t r = find(conn[e]);
            for (int i = 1; i < n; ++i) {
                const std::uint32_t s = find(conn[e + i]);
                if (s != r) parent[s] = r;
            }
        }
    };
    joinAll(mesh.hexes, 8);
    joinAll(mesh.tets, 4);
    joinAll(mesh.pyramids, 5);
    std::vector<std::uint64_t> count(mesh.nodeCount(), 0);
    auto tally = [&](const std::vector<std::uint32_t>& conn, int n) {
        for (std::size_t e = 0; e < conn.size(); e += std::size_t(n)) ++count[find(conn[e])];
    };
    tally(mesh.hexes, 8);
    tally(mesh.tets, 4);
    tally(mesh.pyramids, 5);
    std::vector<std::uint64_t> sizes;
    for (auto c : count) {
        if (c) sizes.push_back(c);
    }
    std::sort(sizes.begin(), sizes.end(), std::greater<>());
    return sizes;
}

}  // namespace vdbmesh
