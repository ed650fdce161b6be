// The .vtu writers' shared part (write_mesh.cpp, write_vtu_parts.cpp): the XML before the
// appended data, from the mesh's counts and the size of each appended array.
#pragma once

#include "vdbmesh/write/write_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vdbmesh::detail {

enum : std::uint8_t {
    VTK_TETRA = 10,
    VTK_HEXAHEDRON = 12,
    VTK_PYRAMID = 14,
    VTK_QUADRATIC_TETRA = 24,
    VTK_QUADRATIC_HEXAHEDRON = 25,
    VTK_QUADRATIC_PYRAMID = 27,
};

struct VtuLayout
{
    std::uint64_t points = 0, cells = 0;
    bool offsets32 = true, compressed = false, labelled = false;
    /// The appended arrays' sizes in the file, in their order: points, connectivity, offsets,
    /// types, kind, case[, label].
    std::vector<std::uint64_t> arrayBytes;
};

std::string vtuXml(const VtuLayout& layout, const MeshFileOptions& options);

}  // namespace vdbmesh::detail
