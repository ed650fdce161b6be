/// @file boundary_faces.h
/// @brief The mesh's boundary surface as element faces: what the FE model's *SURFACE, the .stl
/// and the .ply outputs are made of.
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesh/volume_mesh.h"

#include <array>
#include <vector>

namespace vdbmesh {

/// @brief The faces of exactly one element whose nodes are all edge nodes (any face of one
/// element in a voxel mesh, which has only lattice nodes), sorted by element, then face.
/// Transition faces (a hex face matched by two tet faces) and pyramid faces touch a lattice
/// node, so they never are.
std::vector<ElementFace> boundaryFaces(const VolumeMesh& mesh);

/// @brief A boundary face's corner nodes ordered so that their right-hand normal points out of
/// its element (away from the element's centroid); returns their number (3 or 4).
int outwardFaceCorners(
    const VolumeMesh& mesh, const ElementFace& face, std::array<std::uint32_t, 4>& out);

}  // namespace vdbmesh
