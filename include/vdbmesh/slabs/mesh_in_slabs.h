/// @file mesh_in_slabs.h
/// @brief The mesher and the improvement slab by slab along z (docs/design.md §10): the mesh
/// of meshScan then improveMesh, the same in every byte for any number of slabs.
///
/// The cell mask is cut into slabs of whole layers of leaves, about as many elements each. A
/// slab is meshed with ghost layers on both sides (ghostCells in src/slabs/slab_plan.h: 32
/// cells for the default 3 passes), numbered on its own, split and relaxed; then its owned
/// nodes and elements, renumbered to the unsliced ids (slab-major, docs/design.md §4), go
/// into the mesh and the slab's arrays are freed. The improvement's working memory is then
/// that of one slab and its ghosts; the mesh itself is still whole.
#pragma once

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"

namespace vdbmesh {

/// @brief The most slabs a run may ask for.
constexpr int kMaxSlabs = 1024;

/// @brief The range check of PipelineParams::Mesh::slabs (what it is refused with is in the
/// parameter rules, parameter_rules.h).
/// @throw ParameterError (mesh.slabs) outside [0, kMaxSlabs].
void checkSlabs(int slabs);

struct SlabbedMesh
{
    VolumeMesh mesh;
    ImproveReport improved;
    int slabs = 0;       ///< how many slabs there were (fewer than asked with fewer layers)
    int ghostCells = 0;  ///< the ghost depth on each side, in cells (whole leaf layers)
};

/// @brief meshScan then improveMesh, `slabs` slabs at a time (at least 1).
/// @param ghostLayers for tests: ghost layers of leaves on each side instead of those the
/// improvement needs (-1).
/// @throw what meshScan and improveMesh throw; checkSlabs' errors; std::invalid_argument in
/// voxel mode, with the warp or with no slab.
SlabbedMesh meshInSlabs(const Scan& scan, const MeshParams& params, const ImproveParams& improve,
    int slabs, int ghostLayers = -1);

}  // namespace vdbmesh
