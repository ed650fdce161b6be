/// @file mesh_memory_guard.h
/// @brief The memory guard (issue 10): after classification the counts are known, so the
/// mesh's memory is estimated before any large allocation and refused past a limit.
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

/// @brief Peak bytes of a run that writes a mesh of these counts, over the stages after
/// classification: the mesh arrays (24 bytes a node; 33, 17 and 21 an element), the FE face
/// records, the quality pass and the writer's copies. An upper estimate (the stages do not all
/// hold their memory at once), linear elements (`--order 2` roughly doubles it).
std::uint64_t estimateMeshBytes(
    std::uint64_t nodes, std::uint64_t hexes, std::uint64_t tets, std::uint64_t pyramids);

/// @brief Throws MemoryLimitError when `limit` is nonzero and the estimate exceeds it.
void requireMeshMemory(std::uint64_t nodes, std::uint64_t hexes, std::uint64_t tets,
    std::uint64_t pyramids, std::uint64_t limit);

}  // namespace vdbmesh
