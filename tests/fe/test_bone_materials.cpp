// Materials per element (bone_materials.h): centroid HU and the calibration's binning; label
// materials named after their label's element set, in the model and in the written deck.
#include "support/mesh_files.h"
#include "support/temp_dir.h"

#include "vdbmesh/fe/bone_materials.h"
#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/write/write_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vdbmesh::test {
namespace {

TEST(BoneMaterials, FollowTheCalibration)
{
    DenseImage image;
    image.dims = {12, 12, 12};
    image.values.resize(image.voxelCount());
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 12; ++i)
                image.values[image.index(i, j, k)] =
                    (i >= 2 && i <= 9 && j >= 2 && j <= 9 && k >= 2 && k <= 9) ? float(100 * i)
                                                                               : -1000.0f;
    MeshParams params;
    params.iso = 150;
    const VolumeMesh mesh = meshScan(denseToScan(image), params);
    const auto hu = centroidValues(mesh, image);
    ASSERT_EQ(hu.size(), mesh.elementCount());
    // A hex between x = 4 and 5 has its centroid at HU 450.
    for (std::size_t e = 0; e < mesh.hexCount(); ++e) {
        double cx = 0;
        for (int i = 0; i < 8; ++i) cx += mesh.nodes[3 * mesh.hexes[8 * e + i]] / 8;
        if (std::abs(cx - 4.5) < 1e-9) {
            EXPECT_NEAR(hu[e], 450.0, 1e-9);
        }
    }
    FeModel model;
    BoneMaterialParams bone;
    bone.bins = 4;
    assignBoneMaterials(mesh, image, bone, model);
    ASSERT_EQ(model.materials.size(), 4u);
    EXPECT_LT(model.materials.front().youngsModulus, model.materials.back().youngsModulus);
    // E = 4730 rho^1.56, rho = HU / 1000: no bin above E(900 HU).
    EXPECT_LE(model.materials.back().youngsModulus, 4730.0 * std::pow(0.9, 1.56) + 1e-9);
}

// Issue 26, item 6: `--label-material L4=12000,0.3` with label names made LABEL_23_MATERIAL
// beside an element set called L4.
TEST(BoneMaterials, LabelMaterialsCarryTheLabelsSetName)
{
    VolumeMesh mesh;
    mesh.nodes = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    mesh.edgeNodes = 5;
    mesh.tets = {0, 1, 2, 3, 1, 2, 4, 3};
    mesh.elementLabel = {22, 23};
    const std::map<std::int32_t, std::string> names{{23, "L4"}};
    FeModel model;
    assignHomogeneousMaterial(mesh.elementCount(), 15000, 0.3, model);
    overrideLabelMaterials(mesh, {{23, {12000, 0.3}}}, labelSetNames(names), model);
    ASSERT_EQ(model.materials.size(), 2u);
    EXPECT_EQ(model.materials[1].name, "L4_MATERIAL");
    EXPECT_EQ(model.elementMaterial, (std::vector<std::uint16_t>{0, 1}));
    FeModel unnamed;
    assignHomogeneousMaterial(mesh.elementCount(), 15000, 0.3, unnamed);
    overrideLabelMaterials(mesh, {{23, {12000, 0.3}}}, {}, unnamed);
    EXPECT_EQ(unnamed.materials[1].name, "LABEL_23_MATERIAL");
    // The deck names the element set and the material alike.
    TempDir dir;
    MeshFileOptions options;
    options.model = &model;
    options.labelSetNames = labelSetNames(names);
    writeMesh(dir.file("m.inp"), mesh, options);
    const std::string deck = readBytes(dir.file("m.inp"));
    EXPECT_NE(deck.find("*ELSET, ELSET=L4\n"), std::string::npos);
    EXPECT_NE(deck.find("*MATERIAL, NAME=L4_MATERIAL\n"), std::string::npos);
    EXPECT_NE(deck.find("*ELSET, ELSET=LABEL_22\n"), std::string::npos);
}

}  // namespace
}  // namespace vdbmesh::test
