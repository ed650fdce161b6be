/// @file bone_materials.h
/// @brief Elastic materials per element: homogeneous, per label, or heterogeneous bone from
/// the scan's HU at each element's centroid (DESIGN.md §7).
#pragma once

#include "vdbmesh/dense_image.h"
#include "vdbmesh/fe_model.h"

#include <map>

namespace vdbmesh {

/// @brief HU -> apparent density -> Young's modulus, binned. Defaults: a linear calibration of
/// 0.001 g/cm^3 per HU (water 0, 1000 HU -> 1 g/cm^3; replace it by your phantom's), and
/// Morgan, Bayraktar and Keaveny's vertebral relation E = 4730 rho^1.56 MPa (J Biomech 36(7),
/// 2003, rho apparent density in g/cm^3).
struct BoneMaterialParams
{
    double densityIntercept = 0.0;   ///< g/cm^3
    double densitySlope = 0.001;     ///< g/cm^3 per HU
    double modulusCoefficient = 4730.0;   ///< MPa
    double modulusExponent = 1.56;
    double minimumModulus = 1.0;     ///< MPa, where density <= 0 (soft tissue, noise)
    double poissonRatio = 0.3;
    int bins = 10;                   ///< materials, equal-width in E between min and max
};

/// @brief The scan value at each element's centroid (trilinear), elements in written order.
std::vector<double> centroidValues(const VolumeMesh& mesh, const DenseImage& scan);

/// @brief Bins the elements' moduli into params.bins materials BONE_01.. (each the mean
/// modulus of its elements) and sets model.materials and model.elementMaterial.
void assignBoneMaterials(const VolumeMesh& mesh, const DenseImage& scan, const BoneMaterialParams& params,
    FeModel& model);

/// @brief One material for every element.
void assignHomogeneousMaterial(const VolumeMesh& mesh, double youngsModulus, double poissonRatio, FeModel& model);

/// @brief Elements of each listed label get that label's own material (e.g. PMMA disks),
/// overriding what assignBone/HomogeneousMaterial gave them.
void overrideLabelMaterials(const VolumeMesh& mesh, const std::map<std::int32_t, std::pair<double, double>>& perLabel,
    FeModel& model);

}  // namespace vdbmesh
