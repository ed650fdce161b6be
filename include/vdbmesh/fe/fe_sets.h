/// @file fe_sets.h
/// @brief The FE model's sets (docs/design.md §7): the end node sets along an axis and the boundary
/// faces.
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/vdbmesh.h"

#include <array>

namespace vdbmesh {

/// The defaults are the pipeline's (vdbmesh.h).
struct FeSetsParams
{
    /// Inferior-to-superior axis; any nonzero length.
    std::array<double, 3> axis = PipelineParams::Fe{}.axis;
    /// Nodes within this distance (mm) of the lowest / highest extent along the axis.
    double bandMm = PipelineParams::Fe{}.bandMm;
};

/// @brief Fills axis, inferior/superior node sets and the boundary faces (faces of no other
/// element, made of edge nodes only: transition faces are not boundary) of `model`.
void computeFeSets(const VolumeMesh& mesh, const FeSetsParams& params, FeModel& model);

/// @brief computeFeSets of a mesh read a block at a time (its nodes twice, its hexes and tets
/// once), with its boundary faces known (boundaryFaces, as the slabs of mesh_in_slabs.h give
/// them): the same sets.
void computeFeSets(const MeshBlocks& mesh, const FeSetsParams& params,
    std::vector<ElementFace> boundary, FeModel& model);

}  // namespace vdbmesh
