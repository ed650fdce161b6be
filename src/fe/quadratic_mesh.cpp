#include "vdbmesh/fe/quadratic_mesh.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <stdexcept>

namespace vdbmesh {

namespace {

// Local edges in ABAQUS mid-node order.
constexpr int kHexEdges[12][2] = {
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kTetEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
constexpr int kPyramidEdges[8][2] = {
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};

std::uint64_t
edgeKey(std::uint32_t a, std::uint32_t b)
{
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
}

template<int E>
void
collectEdges(const std::vector<std::uint32_t>& conn, int nodesPerElement, const int (&edges)[E][2],
    std::vector<std::uint64_t>& keys)
{
    for (std::size_t e = 0; e < conn.size(); e += std::size_t(nodesPerElement)) {
        for (const auto& edge : edges)
            keys.push_back(edgeKey(conn[e + edge[0]], conn[e + edge[1]]));
    }
}

template<int E>
std::vector<std::uint32_t>
midNodesOf(const VolumeMesh& mesh, const std::vector<std::uint32_t>& conn, int nodesPerElement,
    const int (&edges)[E][2])
{
    const std::size_t count = conn.size() / std::size_t(nodesPerElement);
    std::vector<std::uint32_t> mids(count * E);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t e = r.begin(); e < r.end(); ++e) {
                const std::uint32_t* c = &conn[e * std::size_t(nodesPerElement)];
                for (int i = 0; i < E; ++i)
                    mids[e * E + std::size_t(i)] =
                        midEdgeNode(mesh, c[edges[i][0]], c[edges[i][1]]);
            }
        });
    return mids;
}

}  // namespace

std::uint32_t
midEdgeNode(const VolumeMesh& mesh, std::uint32_t a, std::uint32_t b)
{
    const std::uint64_t key = edgeKey(a, b);
    const auto at = std::lower_bound(mesh.midEdgeKeys.begin(), mesh.midEdgeKeys.end(), key);
    if (at == mesh.midEdgeKeys.end() || *at != key)
        throw std::logic_error("midEdgeNode: not an edge of the mesh");
    return std::uint32_t(mesh.firstMidEdgeNode() + std::uint64_t(at - mesh.midEdgeKeys.begin()));
}

void
elevateToQuadratic(VolumeMesh& mesh)
{
    if (mesh.quadratic()) return;
    std::vector<std::uint64_t> keys;
    keys.reserve(12 * mesh.hexCount() + 6 * mesh.tetCount() + 8 * mesh.pyramidCount());
    collectEdges(mesh.hexes, 8, kHexEdges, keys);
    collectEdges(mesh.tets, 4, kTetEdges, keys);
    collectEdges(mesh.pyramids, 5, kPyramidEdges, keys);
    tbb::parallel_sort(
        keys.begin(), keys.end());  // unique keys after dedup: any sort gives the same result
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    if (mesh.nodeCount() + keys.size() > 0xffffffffull)
        throw std::length_error("quadratic mesh: more than 2^32 nodes");
    mesh.midEdgeKeys = std::move(keys);
    const std::size_t first = mesh.nodes.size();
    mesh.nodes.resize(first + 3 * mesh.midEdgeKeys.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.midEdgeKeys.size()),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) {
                const std::uint64_t a = mesh.midEdgeKeys[i] >> 32,
                                    b = mesh.midEdgeKeys[i] & 0xffffffffu;
                for (int k = 0; k < 3; ++k)
                    mesh.nodes[first + 3 * i + k] =
                        0.5 * (mesh.nodes[3 * a + k] + mesh.nodes[3 * b + k]);
            }
        });
    mesh.hexMidEdges = midNodesOf(mesh, mesh.hexes, 8, kHexEdges);
    mesh.tetMidEdges = midNodesOf(mesh, mesh.tets, 4, kTetEdges);
    mesh.pyramidMidEdges = midNodesOf(mesh, mesh.pyramids, 5, kPyramidEdges);
}

}  // namespace vdbmesh
