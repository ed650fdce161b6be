/// @file quadratic_mesh.h
/// @brief `--order 2`: quadratic elements from a linear mesh (C3D10 tets, C3D20R hexes,
/// pyramids as collapsed C3D20R), with one mid-edge node per mesh edge.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

namespace vdbmesh {

/// @brief Adds a node at the midpoint of every element edge and fills the per-element
/// mid-edge lists. Edges are numbered by sorting their end-node pairs, so the result does
/// not depend on the thread count. Straight-sided: the mid-edge node of a boundary edge
/// lies on its chord, not on the isosurface.
void elevateToQuadratic(VolumeMesh& mesh);

/// @brief The mid-edge node of edge (a, b) of a quadratic mesh.
std::uint32_t midEdgeNode(const VolumeMesh& mesh, std::uint32_t a, std::uint32_t b);

}  // namespace vdbmesh
