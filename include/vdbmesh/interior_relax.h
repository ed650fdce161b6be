/// @file interior_relax.h
/// @brief Relaxing interior nodes: moving them to lift the elements around them above the warning criteria
/// (issue 7): the boundary, and so the surface, the volume and every boundary node, stays
/// exactly as it was.
///
/// At SDF 1 most warning elements are tets squeezed between a lattice corner and an edge node
/// that fell next to it (corner_warp.h merges such pairs where it can). A corner node inside
/// the mesh can instead step away from the surface: its star (the tets around it) then fills
/// the same polyhedron with better tets.
///
/// - Nodes that move: corner nodes of the lattice whose every element is a tet and every face at
///   them is shared by two tets (not on the boundary), with a warning element in their star.
///   Hex and pyramid corners never move, so hexes stay parallelepipeds of the lattice and the
///   quad faces the tets of cut cells meet stay planar. In hex-tet meshes (`splitHexes`), the
///   hexes at a corner node with a warning tet in its star are first split into the six Kuhn
///   tets of tet mode, which match the cut cells around them; their faces toward hexes that
///   stay become transition faces, like those of cut cells.
/// - A move is a local search: toward the centroid of the node's neighbours (full, half and a
///   quarter step), then a compass search along the axes with halving steps. A position is
///   taken only when every tet of the star keeps a scaled Jacobian above kMinWarpedJacobian and
///   the star is better: fewer warning elements, or as many with a larger smallest
///   warningMargin (element_quality.h).
/// - Up to `passes` passes over the nodes in id order; a pass that moves nothing ends it.
///
/// Why the mesh stays valid: the star's outer faces (the node's link) do not move, and with
/// every tet positive the number of tets over a point inside the link is the link's winding
/// number around it, which does not depend on where the node is: 1 inside, 0 outside. The
/// tets still fill the same polyhedron once, faces still match, and the boundary is
/// untouched.
///
/// Deterministic: nodes are visited in id order on one thread (only the first scoring of all
/// tets is parallel, and each tet's score is its own).
#pragma once

#include "vdbmesh/scan_geometry.h"
#include "vdbmesh/volume_mesh.h"

#include <cstdint>

namespace vdbmesh {

/// @brief Largest number of passes accepted.
constexpr int kMaxRelaxPasses = 10;

struct InteriorRelaxParams
{
    /// Passes over the nodes; 0: off.
    int passes = 0;
    /// Hex-tet meshes only: split the hexes in the way of a move (see above).
    bool splitHexes = false;
    /// The scan's index-to-world map, to find a hex's cell corners (splitHexes).
    ScanGeometry geometry;
};

struct InteriorRelaxReport
{
    std::uint64_t passes = 0;
    std::uint64_t splitHexes = 0;   ///< hexes split into Kuhn tets
    std::uint64_t candidates = 0;   ///< movable nodes with a warning tet, summed over the passes
    std::uint64_t moves = 0;        ///< nodes moved, summed over the passes
};

/// @brief Moves interior nodes of `mesh` (interior_relax.h). Node ids stay; element ids and
/// connectivity stay unless hexes are split (their tets then follow the others).
/// @throw std::invalid_argument for a quadratic mesh or passes outside [0, kMaxRelaxPasses].
InteriorRelaxReport relaxInteriorNodes(VolumeMesh& mesh, const InteriorRelaxParams& params);

}  // namespace vdbmesh
