#include "improve/node_colours.h"

#include "vdbmesh/mesher/lattice_edge.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vdbmesh::detail {

namespace {

// Non-negative residue mod 3 (voxel indices can be negative).
int
residue(std::int64_t i)
{
    return int(((i % 3) + 3) % 3);
}

std::uint8_t
colourOf(int kind, std::int64_t x, std::int64_t y, std::int64_t z)
{
    const int r = residue(x) + 3 * residue(y) + 9 * residue(z);
    return std::uint8_t(kind == 0 ? r : 27 + 3 * r + (kind - 1));
}

}  // namespace

std::vector<std::uint8_t>
latticeColours(const VolumeMesh& mesh, const ScanGeometry& geometry)
{
    std::vector<std::uint8_t> colours(mesh.nodeCount(), kFixedNode);
    const std::uint64_t corners = mesh.cornerNodes, edges = mesh.cornerNodes + mesh.edgeNodes;
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, edges),
        [&](const tbb::blocked_range<std::uint64_t>& r) {
            for (std::uint64_t v = r.begin(); v != r.end(); ++v) {
                const std::array<double, 3> p{
                    mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
                if (v < corners) {
                    const auto q = geometry.worldToIndex(p);
                    colours[v] =
                        colourOf(0, std::llround(q[0]), std::llround(q[1]), std::llround(q[2]));
                } else {
                    const LatticeEdge e = latticeEdgeOf(geometry, p);
                    colours[v] = colourOf(1 + e.axis, e.lower[0], e.lower[1], e.lower[2]);
                }
            }
        });
    return colours;
}

std::uint8_t
mergedNodeColour(std::uint64_t point, const std::vector<std::uint8_t>& colours,
    const std::vector<std::uint32_t>& merged, bool withCorner)
{
    for (std::size_t i = withCorner ? 1 : 0; i < merged.size(); ++i) {
        if (colours[merged[i]] < 27 || colours[merged[i]] == kFixedNode)
            return kFixedNode;  // it took a point's colour before
    }
    const auto at = latticePointOfKey(point);
    return colourOf(0, at[0], at[1], at[2]);
}

ColourClasses
colourClasses(const VolumeMesh& m, const std::vector<std::uint8_t>& colours, std::uint64_t nodeEnd)
{
    constexpr std::uint64_t kNoClash = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t clash = tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(0, m.tetCount()), kNoClash,
        [&](const tbb::blocked_range<std::uint64_t>& r, std::uint64_t found) {
            for (std::uint64_t t = r.begin(); t != r.end(); ++t) {
                const std::uint32_t* n = &m.tets[4 * t];
                for (int i = 0; i < 4; ++i) {
                    for (int j = i + 1; j < 4; ++j) {
                        if (n[i] < nodeEnd && n[j] < nodeEnd && colours[n[i]] < kNodeColours &&
                            colours[n[i]] == colours[n[j]])
                            found = std::min(found, t);
                    }
                }
            }
            return found;
        },
        [](std::uint64_t a, std::uint64_t b) { return std::min(a, b); });
    if (clash != kNoClash) {
        throw std::logic_error("relaxation colours: tet " + std::to_string(clash) +
            " holds two nodes of one colour (a node moved before it was coloured)");
    }
    ColourClasses classes;
    classes.first.assign(kNodeColours + 1, 0);
    for (std::uint64_t v = 0; v < nodeEnd; ++v) {
        if (colours[v] < kNodeColours) ++classes.first[colours[v] + 1u];
    }
    for (int c = 0; c < kNodeColours; ++c) classes.first[c + 1u] += classes.first[c];
    classes.nodes.resize(classes.first.back());
    std::vector<std::uint32_t> fill(classes.first.begin(), classes.first.end() - 1);
    for (std::uint64_t v = 0; v < nodeEnd; ++v) {
        if (colours[v] < kNodeColours) classes.nodes[fill[colours[v]]++] = std::uint32_t(v);
    }
    return classes;
}

}  // namespace vdbmesh::detail
