/// @file element_faces.h
/// @brief ABAQUS face numbering of the written elements (S1..S4 of a C3D4/C3D10, S1..S6 of a
/// C3D8/C3D20), as positions in the element's corner list.
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"

#include <array>
#include <cstdint>

namespace vdbmesh {

constexpr int kTetFaceNodes[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
constexpr int kHexFaceNodes[6][4] = {
    {0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};

/// @brief The corner nodes of face `face` (1-based) of element `element` (written order:
/// hexes, then tets), in face order; returns their number (3 or 4).
inline int
faceCorners(
    const VolumeMesh& mesh, std::uint64_t element, int face, std::array<std::uint32_t, 4>& out)
{
    if (element < mesh.hexCount()) {
        for (int i = 0; i < 4; ++i) out[i] = mesh.hexes[8 * element + kHexFaceNodes[face - 1][i]];
        return 4;
    }
    const std::uint64_t t = element - mesh.hexCount();
    for (int i = 0; i < 3; ++i) out[i] = mesh.tets[4 * t + kTetFaceNodes[face - 1][i]];
    return 3;
}

}  // namespace vdbmesh
