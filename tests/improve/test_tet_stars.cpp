// The stars found on demand (tet_stars.h): for nodes asked for in several batches, in any
// order and more than once, the same tets in the same order as the elements at every node
// give, and the nodes of hexes and pyramids told apart.
#include "improve/tet_stars.h"

#include "mesh/mesh_elements.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace vdbmesh::test {
namespace {

TEST(TetStars, AreTheTetRowsOfTheElementsAtEveryNode)
{
    PhantomParams p;
    p.dims = {40, 40, 32};
    p.noise = 40;
    const DenseImage image = makePhantom(p);
    MeshParams params;
    params.iso = 150;
    params.mode = ElementMode::HEX_PYRAMID_TET;
    VolumeMesh mesh = meshScan(denseToScan(image), params);
    ASSERT_GT(mesh.pyramidCount(), 0u);
    const detail::MeshElements elements(mesh);
    const detail::NodeElements all(elements);
    const std::uint64_t nodes = mesh.cornerNodes + mesh.edgeNodes;
    detail::TetStars stars(mesh, nodes);

    std::vector<std::uint32_t> order(nodes);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    // Three batches, the second repeating half of the first.
    const std::size_t third = order.size() / 3;
    std::vector<std::vector<std::uint32_t>> batches{
        {order.begin(), order.begin() + std::ptrdiff_t(third)},
        {order.begin() + std::ptrdiff_t(third / 2), order.begin() + std::ptrdiff_t(2 * third)},
        {order.begin() + std::ptrdiff_t(2 * third), order.end()}};
    std::uint64_t others = 0, found = 0;
    for (const auto& batch : batches) {
        stars.find(batch);
        for (const std::uint32_t v : batch) {
            bool other = false;
            std::vector<std::uint32_t> tets;
            for (std::uint64_t j = all.first[v]; j < all.first[v + 1]; ++j) {
                const std::uint32_t e = all.elements[j];
                if (elements.isTet(e))
                    tets.push_back(e);
                else
                    other = true;
            }
            ASSERT_EQ(stars.touchesOtherElements(v), other) << "node " << v;
            ASSERT_EQ(stars.found(v), !other) << "node " << v;
            if (other) {
                ++others;
                continue;
            }
            ++found;
            ASSERT_EQ(std::vector<std::uint32_t>(stars.begin(v), stars.end(v)), tets)
                << "node " << v;
        }
    }
    EXPECT_GT(others, 1000u);
    EXPECT_GT(found, 1000u);
}

}  // namespace
}  // namespace vdbmesh::test
