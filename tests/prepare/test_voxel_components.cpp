// Connected components of a voxel mask (voxel_components.h): the run-based labelling against a
// plain flood fill over the voxels.
#include "vdbmesh/prepare/voxel_components.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

namespace vdbmesh::test {
namespace {

// The labelling (runs joined by union-find) against a plain flood fill over the voxels, on
// random masks of several densities, both connectivities, ids and all.
ComponentLabels
floodFillLabels(const std::vector<std::uint8_t>& mask, const std::array<int, 3>& d,
    std::uint8_t value, bool edges)
{
    ComponentLabels out;
    out.id.assign(mask.size(), -1);
    auto at = [&](int x, int y, int z) { return std::size_t(x + d[0] * (y + d[1] * z)); };
    for (int z = 0; z < d[2]; ++z)
        for (int y = 0; y < d[1]; ++y)
            for (int x = 0; x < d[0]; ++x) {
                if (mask[at(x, y, z)] != value || out.id[at(x, y, z)] >= 0) continue;
                const std::int32_t id = std::int32_t(out.sizes.size());
                out.sizes.push_back(0);
                out.firstVoxel.push_back(at(x, y, z));
                out.touchesBorder.push_back(false);
                std::vector<std::array<int, 3>> stack{{x, y, z}};
                out.id[at(x, y, z)] = id;
                while (!stack.empty()) {
                    const auto [a, b, c] = stack.back();
                    stack.pop_back();
                    ++out.sizes.back();
                    if (a == 0 || b == 0 || c == 0 || a == d[0] - 1 || b == d[1] - 1 ||
                        c == d[2] - 1)
                        out.touchesBorder.back() = true;
                    for (int dz = -1; dz <= 1; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                const int n = std::abs(dx) + std::abs(dy) + std::abs(dz);
                                if (n == 0 || n == 3 || (n == 2 && !edges)) continue;
                                const int p = a + dx, q = b + dy, r = c + dz;
                                if (p < 0 || q < 0 || r < 0 || p >= d[0] || q >= d[1] || r >= d[2])
                                    continue;
                                if (mask[at(p, q, r)] != value || out.id[at(p, q, r)] >= 0)
                                    continue;
                                out.id[at(p, q, r)] = id;
                                stack.push_back({p, q, r});
                            }
                }
            }
    return out;
}

TEST(VoxelComponents, LabelsMatchAFloodFillOnRandomMasks)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 60; ++trial) {
        const std::array<int, 3> d{1 + int(rng() % 13), 1 + int(rng() % 11), 1 + int(rng() % 9)};
        const double density = (trial % 6 + 1) / 7.0;
        std::vector<std::uint8_t> mask(std::size_t(d[0]) * std::size_t(d[1]) * std::size_t(d[2]));
        for (auto& m : mask) m = std::uint8_t((rng() % 1000) < density * 1000);
        for (const bool edges : {true, false}) {
            for (const std::uint8_t value : {std::uint8_t(0), std::uint8_t(1)}) {
                const auto got = labelComponents(
                    mask, d, value, edges ? Connectivity::FACE_EDGE_18 : Connectivity::FACE_6);
                const auto want = floodFillLabels(mask, d, value, edges);
                SCOPED_TRACE("trial " + std::to_string(trial) + (edges ? " 18" : " 6") + " value " +
                    std::to_string(value));
                EXPECT_EQ(got.id, want.id);
                EXPECT_EQ(got.sizes, want.sizes);
                EXPECT_EQ(got.firstVoxel, want.firstVoxel);
                EXPECT_EQ(got.touchesBorder, want.touchesBorder);
                const auto statsOnly = labelComponents(mask, d, value,
                    edges ? Connectivity::FACE_EDGE_18 : Connectivity::FACE_6, false);
                EXPECT_TRUE(statsOnly.id.empty());
                EXPECT_EQ(statsOnly.sizes, want.sizes);
                EXPECT_EQ(statsOnly.touchesBorder, want.touchesBorder);
            }
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
