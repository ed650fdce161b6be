// FE-ready decks: end node sets, boundary faces, materials, and the compression test solved by
// CalculiX against the analytic stiffness of a cylinder.
#include "support/fe_cylinder.h"
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/fe/bone_materials.h"
#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/fe/fe_sets.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vdbmesh::test {
namespace {

// The axial component of the TOTALS line CalculiX prints for *NODE PRINT, TOTALS=YES.
double
totalForce(const std::string& dat, int component)
{
    const auto at = dat.find("total force");
    if (at == std::string::npos) return std::nan("");
    std::istringstream s(dat.substr(dat.find('\n', at) + 1));
    double f[3];
    s >> f[0] >> f[1] >> f[2];
    return f[component];
}

TEST(FeModel, CompressedCylinderMatchesEAStrain)
{
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    TempDir dir;
    writeValidationCylinder(dir);
    const double displacement = 0.4;
    for (const char* mode : {"hex-tet", "hex-pyramid-tet", "tet", "voxel"}) {
        SolvedDeck solved;
        solveCylinder(dir, std::string("cyl_") + mode,
            std::string("--iso 500 --sdf 1 --mode ") + mode +
                " --material 10000,0.3 --deck compression --displacement 0.4 --band 0.1 --solver "
                "iterative-scaling",
            solved);
        ASSERT_FALSE(HasFatalFailure());
        const double force = -solved.report.at("axial_force_N").get<double>();
        // fe-run's sum over the nodes against CalculiX's own total.
        EXPECT_NEAR(force, -totalForce(readBytes(dir.file(std::string("cyl_") + mode + ".dat")), 2),
            1e-6 * force);
        const double expected = kCylinderModulus * M_PI * kCylinderRadius * kCylinderRadius *
            displacement / solved.length();
        const double error = (force - expected) / expected;
        std::cout << mode << ": reaction " << force << " N, E A strain " << expected << " N, error "
                  << 100 * error << "%\n";
        if (std::string(mode) == "voxel") {
            EXPECT_LT(std::abs(error), 0.05)
                << "voxel mode";  // staircase area: stated, not required
        } else {
            EXPECT_LT(std::abs(error), 0.02) << mode;
        }
    }
}

TEST(FeModel, ObliqueAxisGivesTheAxisAlignedAnswers)
{
    // The cylinder's axis rotated by 30 degrees about x in world space (the scan's direction
    // matrix): compression goes through *TRANSFORM, torsion through global vectors.
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    TempDir dir;
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    std::ostringstream direction, axis;
    direction.precision(17);
    axis.precision(17);
    direction << "1,0,0,0," << c << "," << -s << ",0," << s << "," << c;
    axis << "0," << -s << "," << c;
    auto r = runCommand(cliPath() +
            " phantom cylinder --dims 32,32,48 --spacing 1,1,1 --radius 12 --length 40 "
            "--direction " +
            direction.str() + " -o cyl.nii.gz -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string common = "--iso 500 --mode hex-tet --material 10000,0.3 --band 0.1 --solver "
                               "iterative-scaling --axis " +
        axis.str();
    SolvedDeck compressed, twisted;
    solveCylinder(dir, "c", common + " --deck compression --displacement 0.4", compressed);
    ASSERT_FALSE(HasFatalFailure());
    EXPECT_NE(
        readBytes(dir.file("c.inp")).find("*TRANSFORM, NSET=SUPERIOR, TYPE=R"), std::string::npos);
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < compressed.deck.nodeCount(); ++i) {
        const double h =
            compressed.deck.nodes[3 * i + 1] * -s + compressed.deck.nodes[3 * i + 2] * c;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
    }
    const double force = -compressed.report.at("axial_force_N").get<double>();
    const double expected =
        kCylinderModulus * M_PI * kCylinderRadius * kCylinderRadius * 0.4 / (hi - lo);
    EXPECT_NEAR(force, expected, 0.02 * expected);
    solveCylinder(dir, "t", common + " --deck torsion --angle 0.5", twisted);
    ASSERT_FALSE(HasFatalFailure());
    const double G = kCylinderModulus / 2.6, J = M_PI * std::pow(kCylinderRadius, 4) / 2;
    const double torque = twisted.report.at("torque_Nmm").get<double>(),
                 expectedTorque = G * J * (0.5 * M_PI / 180) / (hi - lo);
    EXPECT_NEAR(torque, expectedTorque, 0.03 * expectedTorque);
}

}  // namespace
}  // namespace vdbmesh::test

namespace vdbmesh::test {
namespace {

TEST(FeModel, RigidPlatesCarryTheSameLoad)
{
    // With nu = 0 the bonded plates do not restrain any lateral expansion: E A strain again;
    // and the torsion through plates gives the torsion through the end nodes.
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    TempDir dir;
    writeValidationCylinder(dir);
    const std::string abaqus = "--iso 500 --mode hex-tet --dialect abaqus --material 10000,0 "
                               "--deck compression --plates --displacement 0.4 --band 0.1";
    ASSERT_EQ(
        runCommand(cliPath() + " mesh cyl.nii.gz " + abaqus + " -o a.inp -q", dir.path().string())
            .exitCode,
        0);
    EXPECT_NE(readBytes(dir.file("a.inp")).find("*RIGID BODY, TIE NSET=SUPERIOR"),
        std::string::npos);  // no ABAQUS here to run it
    SolvedDeck plates, twisted;
    solveCylinder(dir, "p",
        "--iso 500 --mode hex-tet --material 10000,0 --deck compression --plates --displacement "
        "0.4 --band 0.1 --solver iterative-scaling",
        plates);
    ASSERT_FALSE(HasFatalFailure());
    EXPECT_NE(readBytes(dir.file("p.inp")).find("*RIGID BODY, NSET=SUPERIOR"), std::string::npos);
    const double expected = kCylinderModulus * M_PI * 144.0 * 0.4 / plates.length();
    EXPECT_NEAR(-plates.report.at("axial_force_N").get<double>(), expected, 0.02 * expected);
    solveCylinder(dir, "t",
        "--iso 500 --mode hex-tet --material 10000,0 --deck torsion --plates --angle 0.5 --band "
        "0.1 --solver iterative-scaling",
        twisted);
    ASSERT_FALSE(HasFatalFailure());
    const double G = kCylinderModulus / 2, J = M_PI * std::pow(kCylinderRadius, 4) / 2;
    const double expectedTorque = G * J * (0.5 * M_PI / 180) / twisted.length();
    EXPECT_NEAR(
        twisted.report.at("torque_Nmm").get<double>(), expectedTorque, 0.03 * expectedTorque);
}

TEST(FeModel, L3DeckWithBoneMaterialsRunsInCalculix)
{
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    VDBMESH_REQUIRE_SHARED(vert, "tptbox-l3-ct/sub-ct_seg-vert_label-22_msk.nii.gz");
    TempDir dir;
    auto r = runCommand(cliPath() + " mesh '" + ct + "' --labels '" + vert +
            "' --label 22 --fill-cavities --bone-materials --deck compression --displacement 0.2 "
            "--dialect calculix -o l3.inp -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string deck = readBytes(dir.file("l3.inp"));
    EXPECT_NE(deck.find("*MATERIAL, NAME=BONE_10"), std::string::npos);
    EXPECT_NE(deck.find("*SURFACE, NAME=BOUNDARY, TYPE=ELEMENT"), std::string::npos);
    r = runCommand("ccx -i l3", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const double force = totalForce(readBytes(dir.file("l3.dat")), 2);
    EXPECT_LT(force, 0.0) << "compression pulls the superior end down";
}

TEST(FeModel, IslandsAreRefusedForADeck)
{
    TempDir dir;
    DenseImage image;
    image.dims = {12, 12, 12};
    image.values.assign(image.voxelCount(), 0.0f);
    for (int k = 2; k < 6; ++k)
        for (int j = 2; j < 6; ++j)
            for (int i = 2; i < 6; ++i) image.values[image.index(i, j, k)] = 1000.0f;
    image.values[image.index(9, 9, 9)] = 1000.0f;
    writeImage(dir.file("two.nii"), image);
    const auto r = runCommand(cliPath() +
            " mesh two.nii --iso 500 --min-volume 0 --material 1000,0.3 --deck compression "
            "--displacement 0.05 -o d.inp",
        dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("components"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("d.inp")));
}

}  // namespace
}  // namespace vdbmesh::test
