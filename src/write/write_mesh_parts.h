// Writing a mesh that waits in the slabs' parts (slab_parts.h), a part at a time: a .vtu, a
// .msh or a linear .inp without a load step, the same bytes as writeMesh of the assembled
// mesh. And the frame these writers and writeMesh share.
#pragma once

#include "slabs/slab_parts.h"
#include "util/text_output.h"

#include "vdbmesh/write/write_mesh.h"

#include <cstdint>
#include <functional>
#include <string>

namespace vdbmesh::detail {

/// @brief The frame of writeMesh: the format known, the ids within its limit, `write` into a
/// temporary file, the late text put in, the file renamed into place.
void writeMeshFile(const std::string& path, std::uint64_t nodes, std::uint64_t elements,
    const MeshFileOptions& options, const std::function<void(TextOutput&)>& write);

/// @brief True when writeMeshParts writes `path` with `options`: a .vtu, raw or compressed, a
/// .msh, and an .inp whose model (if any) has no load step (the torsion's moves need the
/// nodes' positions). The parts are linear and unlabelled. The surface formats (.stl, .ply)
/// are not: their faces need the elements' and nodes' positions in any order.
bool writesFromParts(const std::string& path, const MeshFileOptions& options);

/// @brief writeMesh of parts.assemble(), holding one part at a time.
/// @throw std::logic_error where !writesFromParts.
void writeMeshParts(
    const std::string& path, const SlabParts& parts, const MeshFileOptions& options);

/// @brief The formats' writers that writeMeshParts picks from.
void writeVtuParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options);
void writeInpParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options);

}  // namespace vdbmesh::detail
