/// @file release_memory.h
/// @brief Handing freed memory back to the system between stages.
#pragma once

namespace vdbmesh {

/// @brief Returns the pages of freed memory that the allocator keeps for reuse to the system.
/// Allocators keep freed small blocks for blocks of the same size: after a structure of many
/// small blocks (a sparse grid's leaves) is freed, the big arrays that come next cannot reuse
/// its pages, and without this they would be held on top of them until the allocator's decay.
/// jemalloc (the CLI's) purges its arenas; glibc's malloc trims its heap.
void releaseFreedMemory();

}  // namespace vdbmesh
