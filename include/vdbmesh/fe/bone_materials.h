/// @file bone_materials.h
/// @brief Elastic materials per element: homogeneous, per label, or heterogeneous bone from
/// the scan's HU at each element's centroid (docs/design.md §7).
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/vdbmesh.h"

#include <map>

namespace vdbmesh {

/// @brief The scan value at each element's centroid (trilinear), elements in written order.
std::vector<double> centroidValues(const VolumeMesh& mesh, const DenseImage& scan);

/// @brief Bins the elements' moduli into params.bins materials BONE_01.. (each the mean
/// modulus of its elements) and sets model.materials and model.elementMaterial.
void assignBoneMaterials(const VolumeMesh& mesh, const DenseImage& scan,
    const BoneMaterialParams& params, FeModel& model);

/// @brief One material for every one of `elements` elements (a mesh's elementCount()).
void assignHomogeneousMaterial(
    std::uint64_t elements, double youngsModulus, double poissonRatio, FeModel& model);

/// @brief Elements of each listed label get that label's own material (e.g. PMMA disks),
/// overriding what assignBone/HomogeneousMaterial gave them. The material is named after the
/// label's element set (labelSetName with `setNames`): L4_MATERIAL, or LABEL_23_MATERIAL.
void overrideLabelMaterials(const VolumeMesh& mesh,
    const std::map<std::int32_t, std::pair<double, double>>& perLabel,
    const std::map<std::int32_t, std::string>& setNames, FeModel& model);

}  // namespace vdbmesh
