// The relaxation's colours (node_colours.h, docs/design.md §9): the argument that lets one
// colour's nodes move at the same time, checked on random volumes in every mode, the check
// that refuses a colouring where it fails, and the leash that keeps boundary nodes in their
// stars' cells on very anisotropic voxels.
#include "support/mesh_pipeline.h"
#include "support/random_bumps.h"

#include "improve/node_colours.h"
#include "mesh/mesh_elements.h"

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/improve/node_relax.h"
#include "vdbmesh/mesher/lattice_edge.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

namespace vdbmesh::test {
namespace {

// VDBMESH_RANDOM_VOLUMES (200 by default, fewer in the sanitizer trees) scales the volume
// counts below, as it does the other random-volume cases'.
int
volumes(int atTheDefault)
{
    const char* env = std::getenv("VDBMESH_RANDOM_VOLUMES");
    return env ? std::max(2, atTheDefault * std::atoi(env) / 200) : atTheDefault;
}

using Index = std::array<std::int64_t, 3>;

// The voxel that owns node v where the mesher put it: a corner's lattice point, an edge
// node's lower end.
Index
ownerOf(const VolumeMesh& mesh, const ScanGeometry& geometry, std::uint32_t v)
{
    const std::array<double, 3> p{mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
    if (v < mesh.cornerNodes) {
        const auto q = geometry.worldToIndex(p);
        return {std::llround(q[0]), std::llround(q[1]), std::llround(q[2])};
    }
    return latticeEdgeOf(geometry, p).lower;
}

// The cell (its lowest corner) an element of the unmoved mesh lies in: its centroid's.
Index
cellOf(const detail::MeshElements& elements, const ScanGeometry& geometry, std::uint64_t e)
{
    std::array<double, 3> c{0, 0, 0};
    const int n = elements.size(e);
    for (int i = 0; i < n; ++i) {
        const auto p = elements.position(elements.nodes(e)[i]);
        for (int a = 0; a < 3; ++a) c[std::size_t(a)] += p[std::size_t(a)] / n;
    }
    const auto q = geometry.worldToIndex(c);
    return {std::int64_t(std::floor(q[0])), std::int64_t(std::floor(q[1])),
        std::int64_t(std::floor(q[2]))};
}

TEST(NodeColours, OneColoursStarsShareNoElementAndLieACellApart)
{
    std::mt19937_64 rng(2812);
    std::uint64_t checkedNodes = 0;
    const int count = volumes(24);
    for (int n = 0; n < count; ++n) {
        const DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        const Scan scan = denseToScan(image);
        for (ElementMode mode :
            {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}) {
            MeshParams params;
            params.iso = 0.0;
            params.sdf = n % 3 == 0 ? 0.7 : 1.0;
            params.mode = mode;
            VolumeMesh mesh = meshScan(scan, params);
            const std::string what = "volume " + std::to_string(n) + " " + elementModeName(mode);
            const std::vector<std::uint8_t> colours = detail::latticeColours(mesh, image.geometry);
            const std::uint64_t movable = mesh.cornerNodes + mesh.edgeNodes;
            ASSERT_NO_THROW(detail::colourClasses(mesh, colours, movable)) << what;
            const detail::MeshElements elements(mesh);
            const detail::NodeElements stars(elements);
            for (std::uint32_t v = 0; v < movable; ++v) {
                // The lemma the argument rests on: a node's star lies in the cells whose lowest
                // corner is its owning voxel or one below, on every axis. Two nodes of one
                // colour own voxels a multiple of 3 apart on every axis, 3 or more on one: their
                // cells are then at least one whole cell apart on that axis.
                const Index owner = ownerOf(mesh, image.geometry, v);
                const int kind = v < mesh.cornerNodes
                    ? 0
                    : 1 + latticeEdgeOf(image.geometry, elements.position(v)).axis;
                const int r = [&] {
                    int s = 0, f = 1;
                    for (int a = 0; a < 3; ++a, f *= 3)
                        s += f * int(((owner[std::size_t(a)] % 3) + 3) % 3);
                    return s;
                }();
                ASSERT_EQ(int(colours[v]), kind == 0 ? r : 27 + 3 * r + kind - 1)
                    << what << ": node " << v;
                for (std::uint64_t j = stars.first[v]; j < stars.first[v + 1]; ++j) {
                    const Index cell = cellOf(elements, image.geometry, stars.elements[j]);
                    for (int a = 0; a < 3; ++a) {
                        ASSERT_GE(cell[std::size_t(a)], owner[std::size_t(a)] - 1)
                            << what << ": node " << v << " axis " << a;
                        ASSERT_LE(cell[std::size_t(a)], owner[std::size_t(a)])
                            << what << ": node " << v << " axis " << a;
                    }
                }
                ++checkedNodes;
            }
        }
    }
    EXPECT_GT(checkedNodes, 500u * std::uint64_t(count));
}

TEST(NodeColours, WarpedMeshesKeepOneColourOutOfEveryTet)
{
    // The warp merges lattice points into edge nodes, in up to three passes: a target takes its
    // point's colour, a second target at the same point or a target that swallows an earlier
    // one stays put. Without those two rules the relaxation refuses some of these meshes.
    std::mt19937_64 rng(515);
    std::uint64_t merges = 0;
    const int count = volumes(60);
    for (int n = 0; n < count; ++n) {
        const DenseImage image = randomBumpVolume(rng, n % 2 == 1);
        for (ElementMode mode :
            {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}) {
            MeshParams params;
            params.iso = 0.0;
            params.mode = mode;
            ImproveParams improve;
            improve.warpAlpha = n % 3 == 0 ? kMaxWarpAlpha : n % 3 == 1 ? 0.25 : 0.1;
            improve.relaxPasses = 1;
            ImproveReport report;
            ASSERT_NO_THROW(meshAndImprove(denseToScan(image), params, improve, &report))
                << "volume " << n << " " << elementModeName(mode);
            merges += report.warp.moves;
        }
    }
    EXPECT_GT(merges, 15u * std::uint64_t(count));
}

TEST(NodeColours, AColouringWhereATetHoldsTwoNodesOfOneColourIsRefused)
{
    std::mt19937_64 rng(7);
    const DenseImage image = randomBumpVolume(rng, false);
    MeshParams params;
    params.iso = 0.0;
    params.mode = ElementMode::TET;
    const VolumeMesh mesh = meshScan(denseToScan(image), params);
    ASSERT_GT(mesh.tetCount(), 0u);
    std::vector<std::uint8_t> colours = detail::latticeColours(mesh, image.geometry);
    const std::uint64_t movable = mesh.cornerNodes + mesh.edgeNodes;
    EXPECT_NO_THROW(detail::colourClasses(mesh, colours, movable));
    // One node of the first tet given its neighbour's colour, as a node that moved before it
    // was coloured could get.
    colours[mesh.tets[1]] = colours[mesh.tets[0]];
    EXPECT_THROW(detail::colourClasses(mesh, colours, movable), std::logic_error);
}

TEST(NodeColours, BoundaryNodesStayWithinAQuarterVoxelOnEveryAxis)
{
    // Voxels 15 times longer along z than across: the leash's distance (relaxShift times the
    // voxel volume's cube root) is then 0.6 voxel along x and y, and the quarter-voxel box is
    // what keeps each boundary node in its star's cells.
    std::mt19937_64 rng(33);
    std::uint64_t moves = 0;
    for (int n = 0; n < std::max(4, volumes(12)); ++n) {
        DenseImage image = randomBumpVolume(rng, false);
        image.geometry.spacing = {0.2, 0.2, 3.0};
        const Scan scan = denseToScan(image);
        MeshParams params;
        params.iso = 0.0;
        params.mode = ElementMode::TET;
        const VolumeMesh before = meshScan(scan, params);
        ImproveParams improve;
        improve.relaxPasses = 3;
        improve.relaxShift = kMaxRelaxShift;
        ImproveReport report;
        const VolumeMesh after = meshAndImprove(scan, params, improve, &report);
        ASSERT_EQ(after.nodeCount(), before.nodeCount());
        moves += report.relax.boundaryMoves;
        for (std::uint64_t v = before.cornerNodes; v < before.cornerNodes + before.edgeNodes; ++v) {
            const auto from = image.geometry.worldToIndex(
                {before.nodes[3 * v], before.nodes[3 * v + 1], before.nodes[3 * v + 2]});
            const auto to = image.geometry.worldToIndex(
                {after.nodes[3 * v], after.nodes[3 * v + 1], after.nodes[3 * v + 2]});
            for (int a = 0; a < 3; ++a)
                ASSERT_LE(std::abs(to[std::size_t(a)] - from[std::size_t(a)]), 0.25 + 1e-9)
                    << "volume " << n << " node " << v << " axis " << a;
        }
    }
    EXPECT_GT(moves, 0u) << "no boundary node moved: the box was never tried";
}

}  // namespace
}  // namespace vdbmesh::test
