/// @file mesh_validity.h
/// @brief The GoogleTest expectations of docs/design.md §6 on a written mesh (kept apart from
/// mesh_pipeline.h, which the fuzz targets link without GoogleTest).
#pragma once

#include "support/mesh_pipeline.h"

#include <string>

namespace vdbmesh::test {

/// @brief Every invariant docs/design.md §6 asks of `mode`, on both parsed files, as gtest
/// expectations reported with `what`.
void expectMeshValid(const WrittenMesh& w, ElementMode mode, const std::string& what);

/// @brief The warning elements of `mesh` (mesh_quality.h), expecting no error element.
std::uint64_t warningsOf(const VolumeMesh& mesh);

/// @brief Meshes and improves `scan` with 1, 2 and 8 threads, writes each as .inp under `dir`,
/// and expects the same bytes every time (reported with `what`).
void expectSameBytesForAnyThreadCount(const Scan& scan, const MeshParams& params,
    const ImproveParams& improve, const std::string& dir, const std::string& what);

}  // namespace vdbmesh::test
