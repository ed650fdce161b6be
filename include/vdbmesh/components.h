/// @file components.h
/// @brief Connected components of a dense binary mask, with the mesh's own connectivity
/// (DESIGN.md §2): inside voxels 18-connected (faces and edges), outside voxels 6-connected.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace vdbmesh {

enum class Connectivity { FACE_6, FACE_EDGE_18 };

/// @brief Component ids of the voxels equal to `value` in `mask` (x fastest), -1 elsewhere;
/// ids are numbered in first-voxel order, so the result is deterministic. `sizes[id]` is the
/// voxel count. `touchesBorder[id]` is true when the component reaches the volume's border.
/// `firstVoxel[id]` is the index of its first voxel (x fastest).
struct ComponentLabels
{
    std::vector<std::int32_t> id;
    std::vector<std::uint64_t> sizes;
    std::vector<std::uint64_t> firstVoxel;
    std::vector<bool> touchesBorder;
};

/// @param voxelIds false: leave `id` empty (sizes, first voxels and border flags only), which
/// saves 4 bytes per voxel when only the components' statistics are wanted.
ComponentLabels labelComponents(const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
    std::uint8_t value, Connectivity connectivity, bool voxelIds = true);

}  // namespace vdbmesh
