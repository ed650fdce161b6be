// The elements under a mesh's boundary faces, as a small mesh of their own (surface_elements.cpp):
// what the surface writers (.stl, .ply) need of a mesh read a block at a time, the slabs' parts.
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/mesh/volume_mesh.h"

#include <vector>

namespace vdbmesh::detail {

struct SurfaceElements
{
    /// The hexes and tets that own a face, in their order in the mesh, on their nodes only,
    /// renumbered in ascending order of their ids in the mesh.
    VolumeMesh mesh;
    /// The faces, in their order, on those elements.
    std::vector<ElementFace> faces;
};

/// @brief The elements of `blocks` under `faces` (boundary faces, sorted by element: hexes and
/// tets only), read in one pass over the elements and one over the nodes.
SurfaceElements surfaceElements(const MeshBlocks& blocks, const std::vector<ElementFace>& faces);

}  // namespace vdbmesh::detail
