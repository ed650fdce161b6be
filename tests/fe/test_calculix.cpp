// CalculiX, the reference solver, runs a static step on a meshed sphere in every mode. The test
// writes its own small deck around the mesh: material, section, a fixed bottom, a displaced top.
#include "support/mesh_files.h"
#include "support/mesh_pipeline.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/phantom.h"

#include <gtest/gtest.h>

#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(CalculiX, StaticStepRunsOnASphereInEveryMode)
{
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    TempDir dir;
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {20, 20, 20};
    p.spacing = {{1.0, 1.0, 1.0}};
    p.radius = 7.0;
    const DenseImage image = makePhantom(p);
    for (auto mode : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET,
             ElementMode::VOXEL}) {
        const std::string name = std::string("mesh_") + elementModeName(mode);
        MeshParams params;
        params.iso = 500;
        params.mode = mode;
        const auto w = meshAndReadBack(image, params, dir.file(name), InpDialect::CALCULIX);
        double zmin = 1e300, zmax = -1e300;
        for (const auto& n : w.inp.mesh.nodes) {
            zmin = std::min(zmin, n[2]);
            zmax = std::max(zmax, n[2]);
        }
        const std::string deck = "deck_" + std::string(elementModeName(mode));
        {
            std::ofstream f(dir.file(deck + ".inp"));
            f << "*INCLUDE, INPUT=" << name << ".inp\n*NSET, NSET=BOTTOM\n";
            for (std::size_t i = 0; i < w.inp.mesh.nodes.size(); ++i)
                if (w.inp.mesh.nodes[i][2] < zmin + 1.0) f << i + 1 << "\n";
            f << "*NSET, NSET=TOP\n";
            for (std::size_t i = 0; i < w.inp.mesh.nodes.size(); ++i)
                if (w.inp.mesh.nodes[i][2] > zmax - 1.0) f << i + 1 << "\n";
            f << "*MATERIAL, NAME=BONE\n*ELASTIC\n10000., 0.3\n"
                 "*SOLID SECTION, ELSET=ALL, MATERIAL=BONE\n"
                 "*STEP\n*STATIC\n*BOUNDARY\nBOTTOM, 1, 3, 0.\nTOP, 3, 3, -0.1\n"
                 "*NODE PRINT, NSET=TOP\nRF\n*END STEP\n";
        }
        const auto r = runCommand("ccx -i " + deck, dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << elementModeName(mode) << "\n" << r.out << r.err;
        EXPECT_EQ(r.out.find("*ERROR"), std::string::npos) << elementModeName(mode) << "\n"
                                                           << r.out;
        const std::string dat = readBytes(dir.file(deck + ".dat"));
        EXPECT_NE(dat.find("forces"), std::string::npos)
            << elementModeName(mode) << ": no reaction forces in .dat";
    }
}

}  // namespace
}  // namespace vdbmesh::test
