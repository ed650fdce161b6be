#include "vdbmesh/mesh/mesh_components.h"

#include <algorithm>
#include <functional>
#include <numeric>

namespace vdbmesh {

std::vector<std::uint64_t>
componentSizes(const MeshBlocks& mesh)
{
    std::vector<std::uint32_t> parent(mesh.nodes);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (int kind = 0; kind < 3; ++kind) {
        const std::size_t n = std::size_t(kCornersOfKind[kind]);
        mesh.forEachElements(kind, [&](std::uint64_t, const std::vector<std::uint32_t>& conn) {
            for (std::size_t e = 0; e < conn.size(); e += n) {
                const std::uint32_t r = find(conn[e]);
                for (std::size_t i = 1; i < n; ++i) {
                    const std::uint32_t s = find(conn[e + i]);
                    if (s != r) parent[s] = r;
                }
            }
        });
    }
    // Elements per root: fewer than 2^32 (the mesher's id limit).
    std::vector<std::uint32_t> count(mesh.nodes, 0);
    for (int kind = 0; kind < 3; ++kind) {
        const std::size_t n = std::size_t(kCornersOfKind[kind]);
        mesh.forEachElements(kind, [&](std::uint64_t, const std::vector<std::uint32_t>& conn) {
            for (std::size_t e = 0; e < conn.size(); e += n) ++count[find(conn[e])];
        });
    }
    std::vector<std::uint64_t> sizes;
    for (const std::uint32_t c : count) {
        if (c) sizes.push_back(c);
    }
    std::sort(sizes.begin(), sizes.end(), std::greater<>());
    return sizes;
}

std::vector<std::uint64_t>
componentSizes(const VolumeMesh& mesh)
{
    return componentSizes(wholeMeshBlocks(mesh));
}

}  // namespace vdbmesh
