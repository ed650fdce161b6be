/// @file mesh_blocks.h
/// @brief A mesh read a block at a time in id order: a whole mesh as one block of each kind,
/// or the slabs' parts one after another (mesh_in_slabs.h), so that the stages after the
/// mesher (components, FE sets, the writers) need not hold it whole.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace vdbmesh {

struct MeshBlocks
{
    /// fn(first node id, x y z of the nodes from it)
    using Nodes = std::function<void(std::uint64_t, const std::vector<double>&)>;
    /// fn(first element of its kind, node ids of the elements from it)
    using Elements = std::function<void(std::uint64_t, const std::vector<std::uint32_t>&)>;

    std::uint64_t nodes = 0;
    ElementCounts elements;
    /// Every node once, in id order.
    std::function<void(const Nodes&)> forEachNodes;
    /// Every element of a kind (0 hexes, 1 tets, 2 pyramids) once, in order.
    std::function<void(int, const Elements&)> forEachElements;
};

/// The nodes of each element kind of MeshBlocks: hexes, tets, pyramids.
constexpr int kCornersOfKind[3] = {8, 4, 5};

/// @brief `mesh` as one block of each: it must outlive the blocks.
MeshBlocks wholeMeshBlocks(const VolumeMesh& mesh);

}  // namespace vdbmesh
