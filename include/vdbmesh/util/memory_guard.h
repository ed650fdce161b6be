/// @file memory_guard.h
/// @brief Refuse, before allocating, scans that cannot fit in memory.
#pragma once

#include <cstddef>
#include <string>

namespace vdbmesh {

/// @brief Bytes the reader and mesher need per voxel before meshing: the reader's buffer, the
/// dense copy and the sparse grid (about 4 bytes each).
constexpr std::size_t kBytesPerScanVoxel = 12;

/// @brief Memory this process may still use: MemAvailable, or the address-space limit if lower.
std::size_t availableMemoryBytes();

/// @brief Throws InputError naming `what` if `voxels` voxels need more memory than is available,
/// or more than 2^34 voxels (no CT scan is that large; a header that says so is broken).
void requireMemoryFor(const std::string& what, std::size_t voxels);

}  // namespace vdbmesh
