/// @file pipeline_stages.h
/// @brief The stages vdbmesh.h's entry points run, one function each, in the order they run.
#pragma once

#include "vdbmesh/read/scan.h"
#include "vdbmesh/vdbmesh.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh::detail {

/// @brief What the mesher meshes and what the later stages read beside the mesh.
struct Field
{
    Scan scan;
    /// Bone materials: the values after ROI and resampling, before smoothing and masks.
    DenseImage ctImage;
    /// Labels: the grid they were resampled onto (values empty) and the label of each voxel.
    DenseImage labelGrid;
    std::vector<std::int32_t> gridLabels;
    /// The mesh's boundary faces where the slabs found them (mesh_in_slabs.h).
    std::optional<std::vector<ElementFace>> boundaryFaces;
};

/// @brief The scan at `path` as the field to mesh: a .vdb as it is, any other scan slice by
/// slice where nothing needs the whole image (stream_scan.h), else through prepareImage().
Field readField(const std::string& path, const PipelineParams& params, const Progress& progress,
    PipelineResult& result);

/// @brief ROI, resampling, smoothing, labels, clean-up and morphology on a dense image, in
/// DESIGN order, then its sparse grid; each step applied is recorded in `result`.
Field prepareImage(DenseImage image, const PipelineParams& params, const Progress& progress,
    PipelineResult& result);

/// @brief True when a stage after a run in slabs takes the whole mesh (labels by centroid,
/// order 2, bone or label materials, a load case); otherwise the mesh stays in the slabs' parts.
bool wholeAfterSlabs(const PipelineParams& params);

/// @brief The mesher and its improvements, the labels on the elements, RAS, order 2; the
/// scan's grid is released once meshed (field.scan.geometry stays).
/// @throw EmptyMeshError naming the input when nothing is inside (unless allowEmpty).
void meshField(
    Field& field, const PipelineParams& params, const Progress& progress, PipelineResult& result);

/// @brief Node sets, surfaces, materials and the load case of result.mesh; takes the field's
/// boundary faces where the slabs found them.
void buildFeModel(
    Field& field, const PipelineParams& params, const Progress& progress, PipelineResult& result);

/// @brief The components of the mesh (refused with a load case when there are several) and
/// the quality summary.
void inspectMesh(const PipelineParams& params, const Progress& progress, PipelineResult& result);

}  // namespace vdbmesh::detail
