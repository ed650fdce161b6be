/// @file node_relax.h
/// @brief Relaxing nodes to lift the elements around them above the warning criteria (issue
/// 7): interior lattice nodes go where their tets are best; boundary nodes only a little, so
/// that they stay within a tenth of a voxel of the SDF-1 surface.
///
/// At SDF 1 most warning elements are tets squeezed between a lattice corner and an edge node
/// that fell next to it (corner_warp.h merges such pairs where it can), or between two edge
/// nodes near one lattice point. A corner node inside the mesh can step away from the surface,
/// and edge nodes a little apart: the tets then fill (nearly) the same region with better tets.
///
/// - Interior nodes that move: corner nodes of the lattice whose every element is a tet and
///   every face at them is shared by two tets, with a warning element in their star.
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
/// - Boundary nodes (`boundaryShift` > 0) move the same way, but each stays within
///   `boundaryShift` voxels of where it started (where SDF 1 put it), and a position is taken
///   only when the node's new boundary triangles meet no other boundary triangle
///   (surface_index.h).
/// - Up to `passes` passes over the nodes; a pass that moves nothing ends it. A pass takes the
///   nodes colour by colour (docs/design.md §9): a node's colour is its owning voxel's index
///   mod 3 on each axis and its kind (lattice corner, edge along x, y, z), so two nodes of one
///   colour share no element and their stars lie a whole cell apart. All nodes of a colour are
///   judged at the same time against the positions the colours before left, on every thread;
///   their moves, the warning flags of their tets and their new boundary triangles are then
///   applied in id order before the next colour.
/// - Boundary nodes stay inside their own star's cells: besides the distance, each stays
///   within a quarter voxel of where it started along every index axis, which only binds for
///   voxels far from cubes.
///
/// Why the mesh stays valid: for an interior node, the star's outer faces (the node's link) do
/// not move, and with every tet positive the number of tets over a point inside the link is
/// the link's winding number around it, which does not depend on where the node is: 1 inside,
/// 0 outside. The tets still fill the same polyhedron once and faces still match. For a
/// boundary node, the whole mesh's covering number is the winding number of its boundary,
/// which stays 1 inside and 0 outside as long as the boundary does not meet itself (the same
/// argument as the warp's, corner_warp.h).
///
/// Deterministic for any number of threads: a node's move depends only on the positions before
/// its colour, and what a colour changes is applied in one order. The colours are found from
/// where the mesher put the nodes (node_colours.h); a mesh the warp changed is relaxed through
/// improveMesh, which colours the nodes before the warp.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/read/scan_geometry.h"

#include <cstdint>

namespace vdbmesh {

/// @brief Largest number of passes accepted.
constexpr int kMaxRelaxPasses = 10;

/// @brief Largest boundary shift accepted, in voxels.
constexpr double kMaxRelaxShift = 0.25;

struct NodeRelaxParams
{
    /// Passes over the nodes; 0: off.
    int passes = 0;
    /// Hex-tet meshes only: split the hexes in the way of a move (see above).
    bool splitHexes = false;
    /// Boundary (edge) nodes may move too, each at most this many voxels (the cube root of
    /// the voxel volume) from where it starts; 0: the boundary never moves.
    double boundaryShift = 0.0;
    /// The scan's index-to-world map: a hex's cell corners (splitHexes), the voxel size and
    /// the boundary's bucket grid (boundaryShift).
    ScanGeometry geometry;
    /// Its cancel flag is checked before each pass.
    Progress progress;
};

struct NodeRelaxReport
{
    std::uint64_t passes = 0;
    std::uint64_t splitHexes = 0;     ///< hexes split into Kuhn tets
    std::uint64_t candidates = 0;     ///< movable nodes with a warning tet, summed over the passes
    std::uint64_t moves = 0;          ///< nodes moved, summed over the passes
    std::uint64_t boundaryMoves = 0;  ///< of those, boundary nodes
};

/// @brief The range checks of the relaxation's passes and boundary shift, the one place each
/// is written.
/// @throw ParameterError (improve.relaxPasses, improve.relaxShift) outside [0, kMaxRelaxPasses],
/// [0, kMaxRelaxShift].
void checkRelaxPasses(int passes);
void checkRelaxShift(double shiftVoxels);

/// @brief Moves interior nodes of `mesh` (node_relax.h). Node ids stay; element ids and
/// connectivity stay unless hexes are split (their tets then follow the others).
/// @throw std::invalid_argument for a quadratic mesh; the range checks' errors;
/// CancelledError when params.progress is cancelled.
NodeRelaxReport relaxNodes(VolumeMesh& mesh, const NodeRelaxParams& params);

}  // namespace vdbmesh
