// `vdbmesh quality` and the summary after `mesh`: the same numbers from .inp and .vtu, a
// pyramid judged alike in both its written forms, and error elements failing the command.
#include "support/json_file.h"
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/readback/vtu_mesh.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace vdbmesh::test {
namespace {

const char* kNodes =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0.5, 0.5, 0.5\n6, 0, 0, 1\n";

TEST(MeshQuality, ReadInPlaceItIsTheSummaryOfTheCornerCopy)
{
    // The pipeline measures its VolumeMesh where it is; the quality command measures the
    // CornerMesh it reads. Both must give the same report, to the bit, in every mode and order.
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {40, 40, 30};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    for (ElementMode mode : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET,
             ElementMode::VOXEL}) {
        for (const bool quadratic : {false, true}) {
            MeshParams params;
            params.iso = 150;
            params.mode = mode;
            VolumeMesh mesh = meshScan(scan, params);
            if (quadratic) elevateToQuadratic(mesh);
            ASSERT_GT(mesh.elementCount(), 0u);
            EXPECT_EQ(qualityJson(measureMeshQuality(mesh)).dump(),
                qualityJson(measureMeshQuality(cornerMeshOf(mesh))).dump())
                << elementModeName(mode) << (quadratic ? " quadratic" : "");
        }
    }
}

TEST(QualityCommand, PyramidIsJudgedAlikeAsC3D5AndCollapsedC3D8)
{
    TempDir dir;
    std::ofstream(dir.file("c3d5.inp")) << kNodes << "*ELEMENT, TYPE=C3D5\n1, 1, 2, 3, 4, 5\n";
    std::ofstream(dir.file("c3d8.inp"))
        << kNodes << "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 5, 5, 5\n";
    double jacobian[2];
    int i = 0;
    for (const char* name : {"c3d5", "c3d8"}) {
        const auto r =
            runCommand(cliPath() + " quality " + name + ".inp --report " + name + ".json",
                dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto q = readJson(dir.file(std::string(name) + ".json")).at("quality");
        EXPECT_EQ(q.at("errors"), 0);
        EXPECT_NEAR(q.at("volume_mm3").get<double>(), 1.0 / 6.0, 1e-12);
        jacobian[i++] = q.at("types")[0].at("scaled_jacobian").at("min").get<double>();
    }
    EXPECT_NEAR(jacobian[0], std::sqrt(2.0) * 0.5 / (std::sqrt(3.0) / 2), 1e-12);
    EXPECT_EQ(jacobian[0], jacobian[1]);
}

TEST(QualityCommand, InvertedElementFailsAndSliverWarns)
{
    TempDir dir;
    // Tet 1 is positive, tet 2 inverted, tet 3 a sliver (nodes 7-10 nearly coplanar).
    std::ofstream(dir.file("bad.inp"))
        << kNodes
        << "7, 0, 0, 0\n8, 1, 1, 0\n9, 0, 1, 0.00001\n10, 1, 0, 0.00001\n"
           "*ELEMENT, TYPE=C3D4\n1, 1, 2, 4, 6\n2, 1, 4, 2, 6\n3, 7, 8, 9, 10\n";
    auto r = runCommand(cliPath() + " quality bad.inp --report q.json", dir.path().string());
    EXPECT_EQ(r.exitCode, 6);
    EXPECT_NE(r.err.find("bad.inp: 1 error elements"), std::string::npos) << r.err;
    const auto q = readJson(dir.file("q.json")).at("quality");
    EXPECT_EQ(q.at("errors"), 1);
    EXPECT_EQ(q.at("warnings"), 1);
    std::ofstream(dir.file("good.inp")) << kNodes << "*ELEMENT, TYPE=C3D4\n1, 1, 2, 4, 6\n";
    r = runCommand(cliPath() + " quality good.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("C3D4"), std::string::npos) << r.out;
    r = runCommand(cliPath() + " quality missing.inp", dir.path().string());
    EXPECT_NE(r.exitCode, 0);
}

TEST(QualityCommand, MeshReportAgreesWithInpAndVtu)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 64,64,24 --noise 40 -o v.nii.gz -q",
                  dir.path().string())
                  .exitCode,
        0);
    for (const char* mode : {"hex-tet", "hex-pyramid-tet"}) {
        auto r = runCommand(cli + " mesh v.nii.gz --iso 150 --mode " + mode +
                " --dialect calculix -o v.inp --report m.json -q",
            dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        ASSERT_EQ(runCommand(cli + " mesh v.nii.gz --iso 150 --mode " + mode + " -o v.vtu -q",
                      dir.path().string())
                      .exitCode,
            0);
        const auto m = readJson(dir.file("m.json"));
        const auto& q = m.at("quality");
        EXPECT_EQ(q.at("errors"), 0) << mode;
        EXPECT_EQ(q.at("elements"), m.at("counts").at("elements"));
        EXPECT_EQ(q.at("faces").at("transition"), m.at("counts").at("transition_faces"));
        EXPECT_EQ(q.at("faces").at("overshared"), 0);
        EXPECT_EQ(q.at("faces").at("boundary"), m.at("fe").at("boundary_faces"));
        for (const char* file : {"v.inp", "v.vtu"}) {
            r = runCommand(cli + " quality " + file + " --report f.json -q", dir.path().string());
            ASSERT_EQ(r.exitCode, 0) << r.err;
            const auto f = readJson(dir.file("f.json")).at("quality");
            EXPECT_EQ(f.at("warnings"), q.at("warnings")) << file;
            EXPECT_EQ(f.at("strict_warnings"), q.at("strict_warnings")) << file;
            EXPECT_EQ(f.at("faces"), q.at("faces")) << file;
            EXPECT_NEAR(f.at("volume_mm3").get<double>(), q.at("volume_mm3").get<double>(),
                1e-9 * q.at("volume_mm3").get<double>());
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
