/// @file vtu_mesh.h
/// @brief Reads the cells of a VTK XML unstructured grid (.vtu) as corner lists, for
/// `vdbmesh quality`: ASCII data arrays, or appended raw data with UInt32 or UInt64 headers
/// (what vdbmesh and VTK's raw writer produce). Base64 and compressed arrays are refused with
/// a message naming the file.
#pragma once

#include "vdbmesh/quality/mesh_quality.h"

#include <string>

namespace vdbmesh {

/// @throw InputError naming the file and the problem; cells other than (quadratic) tetra,
/// pyramid and hexahedron are counted in `skipped` and left out.
CornerMesh readVtuCorners(const std::string& path, std::uint64_t* skipped = nullptr);

}  // namespace vdbmesh
