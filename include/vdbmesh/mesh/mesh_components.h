/// @file mesh_components.h
/// @brief Connected components of a mesh (elements joined through shared nodes).
#pragma once

#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/mesh/volume_mesh.h"

#include <cstdint>
#include <vector>

namespace vdbmesh {

/// @brief Number of connected components, and their element counts, largest first.
/// O(elements) with a union-find over node ids; deterministic.
std::vector<std::uint64_t> componentSizes(const VolumeMesh& mesh);

/// @brief componentSizes of a mesh read a block at a time (every block joined, then every
/// block counted): the same sizes.
std::vector<std::uint64_t> componentSizes(const MeshBlocks& mesh);

}  // namespace vdbmesh
