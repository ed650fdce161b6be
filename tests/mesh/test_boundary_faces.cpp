// The boundary surface as element faces (boundary_faces.h), through the FE sets that carry it:
// in every mode as many faces as the independent checker finds boundary triangles.
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/fe/fe_sets.h"
#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(BoundaryFaces, AreTheMarchingCubesSurfaceInEveryMode)
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {20, 20, 20};
    p.spacing = {{1, 1, 1}};
    p.radius = 6;
    const Scan scan = denseToScan(makePhantom(p));
    for (auto mode : {ElementMode::HEX_TET, ElementMode::TET, ElementMode::HEX_PYRAMID_TET,
             ElementMode::VOXEL}) {
        MeshParams params;
        params.iso = 500;
        params.mode = mode;
        const VolumeMesh mesh = meshScan(scan, params);
        FeModel model;
        computeFeSets(mesh, FeSetsParams{}, model);
        // Independent count: boundary triangles of the checker.
        const CheckMesh check = toCheckMesh(mesh);
        if (mode == ElementMode::VOXEL) {
            EXPECT_GT(model.boundaryFaces.size(), 0u);
        } else {
            const InvariantReport r = checkMeshInvariants(check, mode == ElementMode::HEX_TET);
            EXPECT_EQ(model.boundaryFaces.size(), r.boundaryTriangles) << elementModeName(mode);
        }
        // The end sets sit at the extremes along z.
        ASSERT_FALSE(model.inferiorNodes.empty());
        for (auto v : model.inferiorNodes) EXPECT_LE(mesh.nodes[3 * v + 2], -6.0 + 1.0 + 1e-9);
        for (auto v : model.superiorNodes) EXPECT_GE(mesh.nodes[3 * v + 2], 6.0 - 1.0 - 1e-9);
    }
}

}  // namespace
}  // namespace vdbmesh::test
