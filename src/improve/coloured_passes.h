// The warp and the relaxation with the nodes' colours (node_colours.h) handed from the one to
// the other: a node the warp merges a lattice point into takes that point's colour, which its
// position no longer tells once the point is gone.
#pragma once

#include "vdbmesh/improve/corner_warp.h"
#include "vdbmesh/improve/node_relax.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

struct SlabScope;  // slab_scope.h

/// @brief warpCornersOntoSurface, keeping `colours` (one per node) with the nodes that stay.
CornerWarpReport warpCornersOntoSurface(
    VolumeMesh& mesh, const CornerWarpParams& params, std::vector<std::uint8_t>& colours);

/// @brief relaxNodes with the nodes' colours given rather than found from their positions, and
/// with `warningTets` (one flag per tet, as splitHexesAtWarningCorners leaves them) when the
/// mesh has not changed since they were scored; they are taken (moved from), not copied.
/// With `scope`, also counts each pass's work at the scope's owned nodes there.
NodeRelaxReport relaxNodes(VolumeMesh& mesh, const NodeRelaxParams& params,
    const std::vector<std::uint8_t>& colours, std::vector<std::uint8_t>* warningTets = nullptr,
    SlabScope* scope = nullptr);

}  // namespace vdbmesh::detail
