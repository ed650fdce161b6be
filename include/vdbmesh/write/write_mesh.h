/// @file write_mesh.h
/// @brief Mesh files by extension: ABAQUS/CalculiX input (.inp), VTK XML unstructured grid
/// (.vtu), Gmsh (.msh), and the boundary surface as STL or PLY. Files appear whole or not at
/// all (written to a temporary name, then renamed).
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesh/id_limit.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/vdbmesh.h"
#include "vdbmesh/write/inp_dialect.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vdbmesh {

/// The defaults of dialect and compress are the pipeline's (vdbmesh.h).
struct MeshFileOptions
{
    InpDialect dialect = PipelineParams::Output{}.dialect;
    /// .vtu only: zlib-compress the appended arrays (vtkZLibDataCompressor; smaller, slower).
    bool compress = PipelineParams::Output{}.compress;
    /// Lines of the .inp *HEADING (tool, input and its hash, the options that change the
    /// mesh); also stored in the .vtu as a comment. Never the thread count.
    std::vector<std::string> heading;
    /// Names of the label element sets; a label without a name is written as LABEL_<n>.
    std::map<std::int32_t, std::string> labelSetNames;
    /// .inp only, optional: node sets INFERIOR/SUPERIOR, element-face surfaces, materials and
    /// sections, and the load step, written after the mesh.
    const FeModel* model = nullptr;
    /// .inp and .vtu, optional: text known only once the mesh is written. The heading then
    /// holds kLateTextPlaceholder n times, and writeMesh() puts the n parts of what this
    /// returns (n times as long) in their places, in order, before the file takes its name.
    /// The input's and the job's digests come this way, so that the hash still running on its
    /// own thread overlaps the write.
    std::function<std::string()> lateText;
};

/// Where MeshFileOptions::lateText goes: 64 NUL characters (the length of a SHA-256 in hex),
/// which no path or option text in a heading can hold.
inline const std::string kLateTextPlaceholder(64, '\0');

/// @brief Whether the format of `path` writes the heading whole and so takes
/// MeshFileOptions::lateText: .inp and .vtu.
bool takesLateText(const std::string& path);

/// The formats writeMesh() knows, for messages.
constexpr const char* kMeshFormatsHint =
    "use .inp (ABAQUS/CalculiX), .vtu (VTK), .msh (Gmsh 4.1), .stl or .ply (the boundary surface)";

/// @brief Writes `mesh` in the format of `path`'s extension: .inp, .vtu (the volume mesh and
/// its cell data), .msh (Gmsh 4.1 binary; labels as physical groups), .stl / .ply (binary; the
/// boundary surface only, faces pointing out).
/// @throw UsageError for an unknown extension or a mesh past outputIdLimit, before any byte; std::runtime_error naming the file
/// when writing fails (e.g. disk full), in which case no file is left behind.
void writeMesh(const std::string& path, const VolumeMesh& mesh, const MeshFileOptions& options);

/// @brief The most nodes and elements the format of `path` holds: an ABAQUS .inp numbers them
/// at most 999 999 999, every other format as many as the ids (kMaxMeshIds).
IdLimit outputIdLimit(const std::string& path, InpDialect dialect);

/// @brief True when writeMesh() knows the extension of `path`.
bool isMeshFileExtension(const std::string& path);

}  // namespace vdbmesh
