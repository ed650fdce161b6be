/// @file mesh_pipeline.h
/// @brief Test helpers: mesh an image with the library, write it, read the files back.
#pragma once

#include "support/mesh_files.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/write/write_mesh.h"

#include <optional>
#include <string>

namespace vdbmesh::test {

struct WrittenMesh
{
    VolumeMesh mesh;  ///< in memory, for counts only; checks use the parsed files
    ParsedMesh inp, vtu;
};

/// @brief The in-memory mesh as the checker's input (for stage tests that write no file).
CheckMesh toCheckMesh(const VolumeMesh& mesh);

/// @brief Meshes `image` (and improves the mesh with `improve`, if given, telling what it did in
/// `report`), writes `stem`.inp and `stem`.vtu and parses both back.
WrittenMesh meshAndReadBack(const DenseImage& image, const MeshParams& params,
    const std::string& stem, InpDialect dialect = InpDialect::ABAQUS,
    const std::optional<ImproveParams>& improve = std::nullopt, ImproveReport* report = nullptr);

/// @brief meshScan, then improveMesh in the mesher's mode.
VolumeMesh meshAndImprove(const Scan& scan, const MeshParams& params, const ImproveParams& improve,
    ImproveReport* report = nullptr);

}  // namespace vdbmesh::test
