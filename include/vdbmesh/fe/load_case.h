/// @file load_case.h
/// @brief The paper's load cases on a model whose sets are computed (fe_sets.h).
#pragma once

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/vdbmesh.h"

#include <cmath>

namespace vdbmesh {

/// The defaults are the pipeline's (vdbmesh.h): no load case.
struct LoadParams
{
    LoadCase loadCase = PipelineParams::Fe{}.loadCase;
    double displacement = PipelineParams::Fe{}.displacementMm;    ///< compression, mm
    double angle = PipelineParams::Fe{}.angleDeg * M_PI / 180.0;  ///< torsion, radians
    bool plates = PipelineParams::Fe{}.plates;                    ///< through rigid end plates
};

/// @brief Sets the load case of the paper's tests on a model whose sets are computed.
/// Compression: inferior nodes fixed along the axis, superior nodes displaced by
/// `displacement` towards inferior, and three pins against rigid-body motion: the inferior
/// node A nearest the inferior centroid fixed in both lateral dofs, the inferior node B
/// farthest from it in the lateral dof perpendicular to AB (that stops rotation about the
/// axis). Torsion: inferior nodes fixed in all dofs, superior nodes given the rigid rotation by
/// `angle` about the axis through the superior centroid, linearised (u = angle * axis x r, as
/// the small-strain analysis assumes), so their axial displacement is zero. With plates the end
/// sets are tied to reference nodes and the superior one is moved instead.
/// @throw UsageError if an end set is empty, the sets overlap, or the axis is not unit length.
void setLoadCase(const VolumeMesh& mesh, const LoadParams& params, FeModel& model);

}  // namespace vdbmesh
