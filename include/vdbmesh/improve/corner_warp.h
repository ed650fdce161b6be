/// @file corner_warp.h
/// @brief Warping lattice points onto the surface (issue 7): at full smoothness, the nodes
/// that crowd a lattice point are merged into one surface node, wherever that provably keeps
/// the mesh valid.
///
/// At SDF 1 an edge node can fall arbitrarily close to a lattice point, and the elements
/// between it and the point's other nodes go flat: that is where the warnings at SDF 1 come
/// from. Isosurface stuffing moves such a point onto the surface. Here the move is made on the
/// finished mesh, one point at a time, and each move is checked before it is made:
///
/// - Candidates: lattice points with an edge node (on one of their six lattice edges) closer
///   than `alpha` of the edge; nearest first, then by lattice point.
/// - Move: one of those near edge nodes (the target) stays where it is; the point's own corner
///   node (inside points) and the point's other edge nodes (all of them first, then only the
///   nearer ones, down to none) become the target. Tets left with two equal nodes are removed.
/// - It is made only when (detail::tryMerge): no hex or pyramid is touched; every changed tet
///   keeps a scaled Jacobian above kMinWarpedJacobian; every face at the target is shared by
///   two tets or is a boundary face of one, and the faces opposite the target form one disc
///   whose rim is the boundary's (so the target's star is a ball); the new boundary triangles
///   meet no other part of the boundary; and the changed tets are no worse (fewer warning
///   elements, or as many with no smaller minimum scaled Jacobian).
/// - Up to kWarpPasses passes over the new mesh, until one makes no move.
///
/// Why the mesh stays valid: the checks keep it a 3-manifold with boundary whose every element
/// is positive; the number of elements over a point is then the winding number of the
/// boundary around it, which is 1 inside and 0 outside as long as the boundary does not meet
/// itself. The boundary stays made of edge nodes, none of which moves: every boundary node is
/// an edge node where SDF 1 puts it (on the SDF-1 surface), but where nodes merged the surface
/// between them is coarser and the volume changes a little (docs/quality.md measures both).
///
/// Deterministic: the moves and the checks depend only on the mesh, never on the thread count.
/// Not for quadratic meshes (warp first, then elevate) or voxel meshes.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/read/scan_geometry.h"

#include <cstdint>

namespace vdbmesh {

/// @brief A changed tet's scaled Jacobian must stay above this: far above rounding, so the
/// sign of every volume is certain.
constexpr double kMinWarpedJacobian = 1e-6;
/// @brief Largest alpha accepted (a fraction of the lattice edge).
constexpr double kMaxWarpAlpha = 0.5;
/// @brief Passes at most; later passes find moves the first one's order blocked.
constexpr int kWarpPasses = 3;

struct CornerWarpParams
{
    /// Lattice points with an edge node closer than this fraction of its edge are warped;
    /// 0: off.
    double alpha = 0.0;
    /// The scan's index-to-world map, to find each edge node's lattice edge.
    ScanGeometry geometry;
};

struct CornerWarpReport
{
    std::uint64_t passes = 0;
    std::uint64_t candidates = 0;   ///< summed over the passes
    std::uint64_t moves = 0;        ///< points moved onto the surface
    std::uint64_t removedTets = 0;  ///< tets that lost their volume
};

/// @brief The range check of the warp distance, the one place it is written.
/// @throw ParameterError (improve.warpAlpha) outside [0, kMaxWarpAlpha].
void checkWarpAlpha(double alpha);

/// @brief Warps the lattice points of `mesh` (corner_warp.h), then removes the emptied tets and
/// the merged nodes, keeping the order of the rest (node groups as VolumeMesh says).
/// @throw std::invalid_argument for a quadratic mesh; checkWarpAlpha's error.
CornerWarpReport warpCornersOntoSurface(VolumeMesh& mesh, const CornerWarpParams& params);

}  // namespace vdbmesh
