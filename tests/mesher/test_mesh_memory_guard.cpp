// The mesh's memory guard (mesh_memory_guard.h): the estimate is linear in the counts with the
// documented bytes per node and element, and the refusal carries the estimate and the limit.
#include "vdbmesh/mesher/mesh_memory_guard.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(MeshMemoryGuard, EstimateIsLinearAndTheRefusalCarriesItsFigures)
{
    EXPECT_EQ(estimateMeshBytes(0, 0, 0, 0), 0u);
    const std::uint64_t node = estimateMeshBytes(1, 0, 0, 0), hex = estimateMeshBytes(0, 1, 0, 0),
                        tet = estimateMeshBytes(0, 0, 1, 0), pyr = estimateMeshBytes(0, 0, 0, 1);
    EXPECT_GE(node, 24u);  // at least the coordinates
    EXPECT_GE(hex, 33u);   // at least connectivity and case
    EXPECT_GE(tet, 17u);
    EXPECT_GE(pyr, 21u);
    EXPECT_EQ(estimateMeshBytes(1000, 20, 300, 4), 1000 * node + 20 * hex + 300 * tet + 4 * pyr);
    const std::uint64_t need = estimateMeshBytes(1u << 20, 1u << 18, 1u << 20, 0);
    EXPECT_NO_THROW(requireMeshMemory(1u << 20, 1u << 18, 1u << 20, 0, 0));  // 0: no limit
    EXPECT_NO_THROW(requireMeshMemory(1u << 20, 1u << 18, 1u << 20, 0, need));
    try {
        requireMeshMemory(1u << 20, 1u << 18, 1u << 20, 0, need - 1);
        FAIL() << "not refused one byte under the estimate";
    } catch (const MemoryLimitError& e) {
        EXPECT_EQ(e.estimatedBytes, need);
        EXPECT_EQ(e.limitBytes, need - 1);
        EXPECT_NE(std::string(e.what()).find("mesh.maxMemoryBytes"), std::string::npos);
    }
}

}  // namespace
}  // namespace vdbmesh::test
