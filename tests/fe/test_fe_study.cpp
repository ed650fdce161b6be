// The validation study of docs/fe-validation.md: every mode, SDF 0.2 and 1.0, two resolutions,
// compression and torsion of the cylinder. Minutes of CalculiX, so not part of CI; run it with
//   build/tests/vdbmesh_tests --gtest_also_run_disabled_tests --gtest_filter='FeStudy.*'
// It prints the table the document quotes and fails if a smooth mode misses the bounds.
#include "support/fe_cylinder.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace vdbmesh::test {
namespace {

TEST(FeStudy, DISABLED_ModesSdfAndResolutions)
{
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    const double G = kCylinderModulus / 2.6, theta = 0.5 * M_PI / 180,
                 J = M_PI * std::pow(kCylinderRadius, 4) / 2;
    std::cout << "| voxel (mm) | mode | order | SDF | solver | elements | compression error | "
                 "torque error | surface shear within 10% |\n"
                 "|---|---|---|---|---|---|---|---|---|\n";
    for (double voxel : {1.0, 0.5}) {
        TempDir dir;
        writeValidationCylinder(dir, voxel);
        for (int order : {1, 2}) {
            if (order == 2 && voxel < 1) continue;  // 2.6M nodes: beyond this machine's patience
            for (const char* mode : {"voxel", "hex-tet", "hex-pyramid-tet", "tet"}) {
                for (double sdf : {0.2, 1.0}) {
                    if (std::string(mode) == "voxel" && sdf < 1)
                        continue;  // SDF moves no voxel node
                    if (order == 2 && sdf < 1) continue;
                    // CalculiX's direct solver where it takes seconds, the iterative one elsewhere.
                    const char* solver = voxel < 1 || order == 2 ? "iterative" : "direct";
                    char common[256];
                    std::snprintf(common, sizeof common,
                        "--iso 500 --sdf %g --mode %s --order %d --solver %s --material 10000,0.3 "
                        "--band %g",
                        sdf, mode, order, solver, 0.1 * voxel);
                    SolvedDeck c, t;
                    solveCylinder(dir, "c",
                        std::string(common) + " --deck compression --displacement 0.4", c);
                    ASSERT_FALSE(HasFatalFailure());
                    solveCylinder(dir, "t", std::string(common) + " --deck torsion --angle 0.5", t);
                    ASSERT_FALSE(HasFatalFailure());
                    const double ea = kCylinderModulus * M_PI * kCylinderRadius * kCylinderRadius *
                        0.4 / c.length();
                    const double compression =
                        (-c.report.at("axial_force_N").get<double>() - ea) / ea;
                    const double gj = G * J * theta / t.length();
                    const double torsion = (t.report.at("torque_Nmm").get<double>() - gj) / gj;
                    const ShearCheck shear = checkSurfaceShear(t, G, theta, 0.10);
                    char row[256];
                    std::snprintf(row, sizeof row,
                        "| %g | %s | %d | %g | %s | %zu | %+.2f%% | %+.2f%% | %.1f%% |\n", voxel,
                        mode, order, sdf, solver, t.deck.elementCount(), 100 * compression,
                        100 * torsion, 100 * shear.fraction());
                    std::cout << row << std::flush;
                    if (std::string(mode) != "voxel" && sdf == 1.0) {
                        EXPECT_LT(std::abs(compression), 0.02) << row;
                        EXPECT_LT(std::abs(torsion), 0.03) << row;
                        EXPECT_GE(shear.fraction(), 0.95) << row;
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
