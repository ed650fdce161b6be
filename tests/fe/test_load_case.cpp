// The paper's load cases (load_case.h) on a small cylinder's sets: compression with its three
// rigid-body pins on the inferior end, torsion about the superior centroid, plates, and the
// refusals.
#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/fe/fe_sets.h"
#include "vdbmesh/fe/load_case.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vdbmesh::test {
namespace {

TEST(LoadCase, CompressionTorsionAndTheirChecks)
{
    PhantomParams p;
    p.shape = PhantomShape::CYLINDER;
    p.dims = {16, 16, 20};
    p.spacing = {{1, 1, 1}};
    p.radius = 5.0;
    p.length = 12.0;
    MeshParams mesher;
    mesher.iso = 500;
    const VolumeMesh mesh = meshScan(denseToScan(makePhantom(p)), mesher);
    FeModel model;
    computeFeSets(mesh, FeSetsParams{}, model);
    ASSERT_FALSE(model.inferiorNodes.empty());

    LoadParams compression;
    compression.loadCase = LoadCase::COMPRESSION;
    compression.displacement = 0.07;
    FeModel c = model;
    setLoadCase(mesh, compression, c);
    EXPECT_EQ(c.loadCase, LoadCase::COMPRESSION);
    EXPECT_DOUBLE_EQ(c.displacement, 0.07);
    // Node A in both lateral dofs, node B in one: three pins, all on the inferior end.
    ASSERT_EQ(c.rigidBodyPins.size(), 3u);
    for (const auto& [node, dof] : c.rigidBodyPins) {
        EXPECT_TRUE(std::binary_search(c.inferiorNodes.begin(), c.inferiorNodes.end(), node));
        EXPECT_GE(dof, 1);
        EXPECT_LE(dof, 3);
    }

    LoadParams torsion;
    torsion.loadCase = LoadCase::TORSION;
    torsion.angle = 0.01;
    FeModel t = model;
    setLoadCase(mesh, torsion, t);
    EXPECT_DOUBLE_EQ(t.angle, 0.01);
    EXPECT_TRUE(t.rigidBodyPins.empty());  // the inferior end is fixed in every dof
    double centroid[3] = {0, 0, 0};
    for (auto v : t.superiorNodes)
        for (int a = 0; a < 3; ++a)
            centroid[a] += mesh.nodes[3 * v + a] / double(t.superiorNodes.size());
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.rotationCentre[a], centroid[a], 1e-9);

    LoadParams plates = compression;
    plates.plates = true;
    FeModel withPlates = model;
    setLoadCase(mesh, plates, withPlates);
    EXPECT_TRUE(withPlates.plates);
    EXPECT_TRUE(withPlates.rigidBodyPins.empty());  // the plates hold the ends

    FeModel empty = model;
    empty.superiorNodes.clear();
    EXPECT_THROW(setLoadCase(mesh, compression, empty), UsageError);
    FeModel skew = model;
    skew.axis = {0, 0, 2};
    EXPECT_THROW(setLoadCase(mesh, compression, skew), UsageError);
}

}  // namespace
}  // namespace vdbmesh::test
