/// @file mesh_memory_guard.h
/// @brief The memory guard (issue 10): after classification the counts are known, so the
/// memory of the mesh and of the stages after it is estimated before any large allocation and
/// refused past a limit.
#pragma once

#include "vdbmesh/util/errors.h"

#include <cstdint>
#include <stdexcept>

namespace vdbmesh {

/// @brief A mesh would need more memory than allowed (exit 7): the estimate and the limit.
struct MemoryLimitError : detail::WordedError<std::runtime_error>
{
    MemoryLimitError(
        const std::string& text, std::uint64_t estimatedBytes, std::uint64_t limitBytes)
        : WordedError(text), estimatedBytes(estimatedBytes), limitBytes(limitBytes)
    {}
    std::uint64_t estimatedBytes;
    std::uint64_t limitBytes;
};

/// @brief What the mesher makes, as the guard sees it right after classification.
struct MeshCounts
{
    std::uint64_t nodes = 0, edgeNodes = 0;  ///< edge nodes: the boundary's
    std::uint64_t hexes = 0, tets = 0, pyramids = 0;
};

/// @brief The stages that run on the mesh after the mesher (the pipeline's, vdbmesh.h); the
/// default is the mesher alone.
struct MeshMemoryPlan
{
    bool improve = false;  ///< the split and the relaxation
    bool quality = false;  ///< the quality summary
    bool model = false;    ///< the FE model and a written mesh file
    int order = 1;         ///< 2: the mid-edge nodes and their lists too
    /// In slabs: the stages after them take the whole mesh, read back (labels, order 2, bone
    /// or label materials, a load case); false: they read the slabs' parts one at a time.
    bool wholeAfterSlabs = true;
};

/// @brief Peak bytes a run needs beyond what it holds when the mesher starts (the scan's grid,
/// `gridBytes`, included there): the mesher's, or a later stage's less the grid, which is
/// released once meshed. Each stage's cost is the mesh's arrays (24 bytes a node; 33, 17 and
/// 21 an element) and what the stage holds beside them, bytes per tet, hex and boundary node
/// fitted to the peaks measured on phantoms and CT (docs/benchmarks.md, session 25), with a
/// margin: measured peaks fall between 0.8 and 1 times it on meshes of a million elements or
/// more (below that, the allocator's own few MiB weigh more and the estimate is high).
std::uint64_t estimateRunBytes(
    const MeshCounts& counts, std::uint64_t gridBytes, const MeshMemoryPlan& plan);

/// @brief estimateRunBytes for a run in slabs (mesh_in_slabs.h): the mesher, the improvement
/// and the quality census of the largest slab with its ghosts (`largestSlab`, while the grid is
/// held); then, with plan.wholeAfterSlabs, the whole mesh read back and the stages after the
/// slabs on it, else those stages on the parts: a part in memory at a time beside what grows
/// with the whole mesh (the boundary faces, the components' union-find over its nodes).
std::uint64_t estimateSlabbedRunBytes(const MeshCounts& whole, const MeshCounts& largestSlab,
    std::uint64_t gridBytes, const MeshMemoryPlan& plan);

/// @brief `bytes` in whole MiB, rounded up, as the guard's messages write them ("203").
std::string roundedMiB(std::uint64_t bytes);

/// @brief The message of a MemoryLimitError for `counts` needing `need` bytes past `limit`.
std::string memoryLimitMessage(const MeshCounts& counts, std::uint64_t need, std::uint64_t limit);

/// @brief Throws MemoryLimitError when `limit` is nonzero and estimateRunBytes exceeds it.
void requireMeshMemory(const MeshCounts& counts, std::uint64_t gridBytes,
    const MeshMemoryPlan& plan, std::uint64_t limit);

}  // namespace vdbmesh
