// The memory guard (mesh_memory_guard.h): the estimate holds at least the mesh's arrays, grows
// with every count and with every stage planned, gives the grid's memory back to the stages
// after the mesher, and the refusal carries the estimate and the limit. That it holds measured
// peaks is Profile.MemoryEstimateHoldsThePeakWithinAThirdBelowIt.
#include "vdbmesh/mesher/mesh_memory_guard.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(MeshMemoryGuard, EstimateGrowsWithTheMeshAndTheStagesAndTheRefusalCarriesItsFigures)
{
    const MeshCounts counts{1u << 20, 1u << 16, 1u << 18, 1u << 20, 0};
    const MeshMemoryPlan mesherAlone;
    const std::uint64_t bare = estimateRunBytes(counts, 0, mesherAlone);
    EXPECT_GE(bare, 24u * counts.nodes + 33u * counts.hexes + 17u * counts.tets);
    for (auto bigger :
        {&MeshCounts::nodes, &MeshCounts::edgeNodes, &MeshCounts::hexes, &MeshCounts::tets}) {
        MeshCounts more = counts;
        more.*bigger *= 2;
        MeshMemoryPlan all;
        all.improve = all.quality = all.model = true;
        EXPECT_GT(estimateRunBytes(more, 0, all), estimateRunBytes(counts, 0, all));
    }
    MeshMemoryPlan plan;
    std::uint64_t last = bare;
    for (bool MeshMemoryPlan::*stage :
        {&MeshMemoryPlan::model, &MeshMemoryPlan::quality, &MeshMemoryPlan::improve}) {
        plan.*stage = true;
        const std::uint64_t now = estimateRunBytes(counts, 0, plan);
        EXPECT_GE(now, last);
        last = now;
    }
    EXPECT_GT(last, bare);
    plan.order = 2;
    EXPECT_GT(estimateRunBytes(counts, 0, plan), last);
    plan.order = 1;
    // The grid is freed once meshed: the later stages need less beyond it, the mesher not.
    EXPECT_LT(estimateRunBytes(counts, 64u << 20, plan), last);
    EXPECT_EQ(estimateRunBytes(counts, 1u << 30, plan), estimateRunBytes(counts, 0, mesherAlone));

    const std::uint64_t need = estimateRunBytes(counts, 0, plan);
    EXPECT_NO_THROW(requireMeshMemory(counts, 0, plan, 0));  // 0: no limit
    EXPECT_NO_THROW(requireMeshMemory(counts, 0, plan, need));
    try {
        requireMeshMemory(counts, 0, plan, need - 1);
        FAIL() << "not refused one byte under the estimate";
    } catch (const MemoryLimitError& e) {
        EXPECT_EQ(e.estimatedBytes, need);
        EXPECT_EQ(e.limitBytes, need - 1);
        EXPECT_NE(std::string(e.what()).find("mesh.maxMemoryBytes"), std::string::npos);
    }
}

}  // namespace
}  // namespace vdbmesh::test
