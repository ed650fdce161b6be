// The torsion half of the paper's validation: the cylinder twisted by a small angle, its
// torque against G J theta / L and its surface shear stress against G theta r / L, solved by
// CalculiX through `vdbmesh fe-run`.
#include "support/fe_cylinder.h"
#include "support/mesh_files.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <tuple>

namespace vdbmesh::test {
namespace {

constexpr double kPoisson = 0.3, kAngleDeg = 0.5;

void
expectTorsionMatchesTheory(const std::string& mode, const std::string& extra, bool smooth)
{
    TempDir dir;
    writeValidationCylinder(dir);
    SolvedDeck solved;
    solveCylinder(dir, "tor",
        "--iso 500 --sdf 1 --mode " + mode + " " + extra +
            " --material 10000,0.3 --deck torsion --angle 0.5 --band 0.1",
        solved);
    if (::testing::Test::HasFatalFailure()) return;
    const bool scaling = extra.find("iterative-scaling") != std::string::npos;
    EXPECT_NE(readBytes(dir.file("tor.inp"))
                  .find(scaling ? "*STATIC, SOLVER=ITERATIVE SCALING\n"
                                : "*STATIC, SOLVER=ITERATIVE CHOLESKY\n"),
        std::string::npos);
    const double G = kCylinderModulus / (2 * (1 + kPoisson)), theta = kAngleDeg * M_PI / 180;
    const double J = M_PI * std::pow(kCylinderRadius, 4) / 2;
    const double expected = G * J * theta / solved.length();
    const double torque = solved.report.at("torque_Nmm").get<double>();
    const double error = (torque - expected) / expected;
    const ShearCheck shear = checkSurfaceShear(solved, G, theta, 0.10);
    std::cout << mode << " " << extra << ": torque " << torque << " N mm, G J theta / L "
              << expected << " N mm, error " << 100 * error
              << "%; surface shear within 10%: " << shear.within << " of " << shear.elements << " ("
              << 100 * shear.fraction() << "%)\n";
    EXPECT_GT(shear.elements, 100u) << "the middle half of the surface has elements";
    if (smooth) {
        EXPECT_LT(std::abs(error), 0.03) << mode;
        EXPECT_GE(shear.fraction(), 0.95) << mode;
    } else {
        EXPECT_LT(std::abs(error), 0.10) << "voxel mode: stated, not required";
    }
}

class CylinderTorsion : public ::testing::TestWithParam<std::tuple<const char*, int>>
{};

// Each deck on the iterative solver that solved it fastest here (docs/testing.md): SPOOLES,
// ccx's direct default, took 5x longer on the linear decks and minutes on the quadratic ones;
// the quadratic tet deck is the one where the Cholesky preconditioner pays for its factorisation.
TEST_P(CylinderTorsion, TorqueAndSurfaceShearMatchTheory)
{
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    const std::string mode = std::get<0>(GetParam());
    const int order = std::get<1>(GetParam());
    const std::string solver = order == 2 && mode == "tet" ? "iterative" : "iterative-scaling";
    expectTorsionMatchesTheory(
        mode, (order == 2 ? "--order 2 --solver " : "--solver ") + solver, mode != "voxel");
}

INSTANTIATE_TEST_SUITE_P(Modes, CylinderTorsion,
    ::testing::Combine(
        ::testing::Values("hex-tet", "hex-pyramid-tet", "tet", "voxel"), ::testing::Values(1, 2)),
    [](const auto& info) {
        std::string n = std::get<0>(info.param);
        for (char& c : n) c = c == '-' ? '_' : c;
        return n + "_order" + std::to_string(std::get<1>(info.param));
    });

}  // namespace
}  // namespace vdbmesh::test
