/// @file fe_cylinder.h
/// @brief The validation cylinder of the FE issue (along z, radius 12 mm in 1 mm voxels,
/// length 40 mm, E = 10 GPa), meshed into a deck and solved by `vdbmesh fe-run`.
#pragma once

#include "support/temp_dir.h"

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/readback/inp_deck.h"

#include <nlohmann/json.hpp>

#include <string>

namespace vdbmesh::test {

constexpr double kCylinderRadius = 12.0, kCylinderModulus = 10000.0;

/// @brief Writes the phantom as cyl.nii.gz into `dir`; `voxel` mm voxels (1 by default).
void writeValidationCylinder(const TempDir& dir, double voxel = 1.0);

struct SolvedDeck
{
    nlohmann::json report;  ///< fe-run's --report
    InpDeck deck;
    CcxDat dat;
    double zmin = 0, zmax = 0;  ///< the mesh's extent along the axis
    double length() const { return zmax - zmin; }
};

/// @brief `vdbmesh mesh cyl.nii.gz <meshOptions> -o <name>.inp`, then `vdbmesh fe-run`.
/// Fails the calling test (gtest assertions) when either command fails.
void solveCylinder(
    const TempDir& dir, const std::string& name, const std::string& meshOptions, SolvedDeck& out);

/// @brief Surface elements (SURFACE_ELEMENTS) with centroids in the middle half of the length:
/// how many there are, and how many have an element-mean integration-point shear stress
/// tau_theta_z within `tolerance` (relative) of G * angle * r_c / L.
struct ShearCheck
{
    std::size_t elements = 0, within = 0;
    double fraction() const { return elements ? double(within) / double(elements) : 0.0; }
};
ShearCheck checkSurfaceShear(
    const SolvedDeck& solved, double shearModulus, double angle, double tolerance);

}  // namespace vdbmesh::test
