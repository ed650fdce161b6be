// The slab-major id order (mesher/slab_order.h, docs/design.md §4): every node group and every
// element kind runs through the layers of leaves from low to high z, so that a slab of whole
// layers owns one contiguous range of each, and the mesh's layer ends say where each layer's
// elements end, also after the hex split and the warp took elements out or put new ones in.
#include "support/mesh_pipeline.h"
#include "support/random_bumps.h"

#include "improve/hex_split.h"
#include "mesher/slab_order.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace vdbmesh::test {
namespace {

using openvdb::Coord;

TEST(SlabOrder, SortsLeavesByZThenYThenXOfTheirOrigin)
{
    const std::vector<Coord> origins = {Coord(0, 0, 8), Coord(8, -8, 0), Coord(-8, 0, 0),
        Coord(0, 0, 0), Coord(-8, 8, -8), Coord(8, 0, 8)};
    EXPECT_EQ(detail::slabMajorOrder(origins), (std::vector<std::size_t>{4, 1, 2, 3, 0, 5}));
    EXPECT_TRUE(detail::slabMajorOrder({}).empty());
}

long
layerOf(double zIndex)
{
    return long(std::floor(zIndex / 8.0));
}

// The layers the cell of an element may lie in, [first, second]: its cell [k, k + 1] along z
// holds its nodes (edge nodes lie inside their edges at SDF 0.5, and no element of positive
// volume has all its nodes on one face), so k is the floor of its lowest node; voxel mode's
// nodes sit half a voxel below and above their voxel's. The warp moves lattice nodes up to
// `kWarpReach` off their cell, and merged nodes take their lattice point's place: then k lies
// in [ceil(highest - 1 - reach), floor(lowest + reach)].
constexpr double kWarpReach = 0.3;

std::pair<long, long>
elementLayers(const VolumeMesh& mesh, const ScanGeometry& geometry, const std::uint32_t* nodes,
    int count, bool voxel, bool warped)
{
    double lowest = 1e300, highest = -1e300;
    for (int i = 0; i < count; ++i) {
        const double z = geometry.worldToIndex(
            {mesh.nodes[3 * std::size_t(nodes[i])], mesh.nodes[3 * std::size_t(nodes[i]) + 1],
                mesh.nodes[3 * std::size_t(nodes[i]) + 2]})[2];
        lowest = std::min(lowest, z);
        highest = std::max(highest, z);
    }
    if (voxel) return {layerOf(std::round(lowest + 0.5)), layerOf(std::round(lowest + 0.5))};
    if (!warped) return {layerOf(std::floor(lowest + 1e-9)), layerOf(std::floor(lowest + 1e-9))};
    return {layerOf(std::ceil(highest - 1.0 - kWarpReach - 1e-9)),
        layerOf(std::floor(lowest + kWarpReach + 1e-9))};
}

// Every group's nodes in non-decreasing layer (not after the warp: merged nodes stand for
// lattice points); each kind's elements between two layer ends in one layer, a higher one
// than the range before.
void
expectSlabMajor(const VolumeMesh& mesh, const ScanGeometry& geometry, bool voxel, bool warped,
    const std::string& what)
{
    ASSERT_FALSE(mesh.layerEnds.empty()) << what;
    EXPECT_EQ(mesh.layerEnds.back().hexes, mesh.hexCount()) << what;
    EXPECT_EQ(mesh.layerEnds.back().tets, mesh.tetCount()) << what;
    EXPECT_EQ(mesh.layerEnds.back().pyramids, mesh.pyramidCount()) << what;
    const std::uint64_t groups[4] = {0, mesh.cornerNodes, mesh.cornerNodes + mesh.edgeNodes,
        mesh.cornerNodes + mesh.edgeNodes + mesh.centreNodes};
    for (int g = 0; g < 3 && !warped; ++g) {
        long last = -1000000;
        for (std::uint64_t v = groups[g]; v < groups[g + 1]; ++v) {
            const double z = geometry.worldToIndex(
                {mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]})[2];
            // The owning voxel: a corner's own, an edge node's lower end, a centre's cell.
            const long layer = layerOf(voxel ? std::round(z + 0.5) : std::floor(z + 1e-9));
            ASSERT_GE(layer, last) << what << ": node group " << g << ", node " << v;
            last = layer;
        }
    }
    struct Kind
    {
        const std::vector<std::uint32_t>& ids;
        int size;
        std::uint64_t ElementCounts::*end;
    };
    for (const Kind& k :
        {Kind{mesh.hexes, 8, &ElementCounts::hexes}, Kind{mesh.tets, 4, &ElementCounts::tets},
            Kind{mesh.pyramids, 5, &ElementCounts::pyramids}}) {
        std::uint64_t begin = 0;
        long last = -1000000;
        for (const ElementCounts& layerEnd : mesh.layerEnds) {
            const std::uint64_t end = layerEnd.*k.end;
            ASSERT_GE(end, begin) << what;
            // The layers every element of the range may lie in: one of them, above the last.
            long first = last + 1, second = 1000000;
            for (std::uint64_t e = begin; e < end; ++e) {
                const auto l = elementLayers(
                    mesh, geometry, &k.ids[std::size_t(k.size) * e], k.size, voxel, warped);
                first = std::max(first, l.first);
                second = std::min(second, l.second);
                ASSERT_LE(first, second) << what << ": element " << e << " of size " << k.size;
            }
            if (end > begin) last = first;
            begin = end;
        }
    }
}

TEST(SlabOrder, EveryIdKindRunsThroughTheLeafLayersInZOrder)
{
    std::mt19937_64 rng(2026);
    std::uint64_t removedTets = 0;
    for (int n = 0; n < 6; ++n) {
        DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        image.geometry.spacing = {0.7, 1.1, 0.45};
        image.geometry.origin = {-20.0, 3.5, 110.0};
        if (n % 3 == 2) image.geometry.direction = {1, 0, 0, 0, -1, 0, 0, 0, 1};  // mirrored
        const Scan scan = denseToScan(image);
        for (ElementMode mode : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET,
                 ElementMode::TET, ElementMode::VOXEL}) {
            MeshParams params;
            params.iso = 0.0;
            params.sdf = 0.5;
            params.mode = mode;
            VolumeMesh mesh = meshScan(scan, params);
            const std::string what = "volume " + std::to_string(n) + ", " + elementModeName(mode);
            expectSlabMajor(mesh, image.geometry, mode == ElementMode::VOXEL, false, what);
            if (mode != ElementMode::HEX_TET) continue;
            // Every other hex split: its tets join the tets of its own layer.
            std::vector<std::uint8_t> split(mesh.hexCount());
            for (std::size_t h = 0; h < split.size(); ++h) split[h] = std::uint8_t(rng() % 2);
            detail::splitHexesIntoKuhnTets(mesh, split, image.geometry);
            expectSlabMajor(mesh, image.geometry, false, false, what + ", split");
            // The warp moves lattice nodes (less than half a voxel) and drops emptied tets.
            VolumeMesh warped = meshScan(scan, params);
            ImproveParams improve;
            improve.warpAlpha = 0.3;
            improve.relaxPasses = 0;
            removedTets += improveMesh(warped, image.geometry, mode, improve).warp.removedTets;
            expectSlabMajor(warped, image.geometry, false, true, what + ", warp");
        }
    }
    EXPECT_GT(removedTets, 0u);  // the warp's compaction was exercised
}

}  // namespace
}  // namespace vdbmesh::test
