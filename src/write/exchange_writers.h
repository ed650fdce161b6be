/// @file exchange_writers.h
/// @brief The exchange formats writeMesh() dispatches to besides .inp and .vtu: Gmsh .msh 4.1
/// binary (write_gmsh.cpp), and the boundary surface as binary STL and PLY
/// (write_surface.cpp). All little-endian, as the formats require (and as the hosts we build
/// for are).
#pragma once

#include "util/text_output.h"

#include "vdbmesh/mesh/mesh_blocks.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/write/write_mesh.h"

namespace vdbmesh::detail {

/// @brief Gmsh of the mesh in `blocks`; `whole` is the same mesh whole where there is one (its
/// labels and mid-edge nodes are written from it), null for a linear, unlabelled mesh read a
/// block at a time (the slabs' parts).
void writeGmsh(TextOutput& out, const MeshBlocks& blocks, const VolumeMesh* whole,
    const MeshFileOptions& options);
/// @brief The surface of `faces` (boundaryFaces of `mesh`, or of the mesh `mesh` was cut from by
/// surfaceElements) as binary STL and PLY.
void writeStl(TextOutput& out, const VolumeMesh& mesh, const std::vector<ElementFace>& faces,
    const MeshFileOptions& options);
void writePly(TextOutput& out, const VolumeMesh& mesh, const std::vector<ElementFace>& faces,
    const MeshFileOptions& options);

/// @brief The bytes of `value` as they are in memory.
template<typename T>
void
putRaw(TextOutput& out, const T& value)
{
    out.put(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace vdbmesh::detail
