// One warp move of corner_warp.h: merge a few nodes into one surface node, or leave the mesh
// untouched when the result could be invalid or worse.
#pragma once

#include "improve/surface_index.h"
#include "mesh/mesh_elements.h"

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/quality/element_quality.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace vdbmesh::detail {

/// @brief Merges every node of `merged` into `target` (a surface node, which does not move)
/// when all of these hold, and returns whether it did:
/// - no hex or pyramid holds a merged node or the target (their corners never move);
/// - every tet that changes keeps a scaled Jacobian above kMinWarpedJacobian; tets left with
///   two equal nodes are removed (marked with kRemovedElement);
/// - around the target, every face is shared by two tets or is a boundary face (all its nodes
///   surface nodes) of one; the faces opposite the target form one disc whose rim is the
///   boundary faces' (the target's star is a ball, so the mesh stays a manifold);
/// - the new boundary triangles at the target meet no other boundary triangle (`surface`);
/// - the tets that change (or go) had more warning elements than the changed ones have, or as
///   many with no larger minimum scaled Jacobian.
/// `removedNode` flags the nodes earlier merges removed.
bool tryMerge(const MeshElements& mesh, const NodeElements& stars, SurfaceIndex& surface,
    SurfaceIndex::Marks& marks, const std::vector<bool>& removedNode,
    const std::vector<std::uint32_t>& merged, std::uint32_t target);

}  // namespace vdbmesh::detail
