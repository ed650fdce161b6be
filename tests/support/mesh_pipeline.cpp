#include "support/mesh_pipeline.h"

#include "support/mesh_invariants.h"

#include "vdbmesh/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vdbmesh::test {

CheckMesh
toCheckMesh(const VolumeMesh& mesh)
{
    CheckMesh check;
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) check.nodes.push_back({mesh.nodes[3 * n], mesh.nodes[3 * n + 1], mesh.nodes[3 * n + 2]});
    auto add = [&](const std::vector<std::uint32_t>& conn, int n, ElementKind kind) {
        for (std::size_t e = 0; e < conn.size(); e += std::size_t(n)) {
            CheckElement el;
            el.kind = kind;
            for (int i = 0; i < n; ++i) el.nodes[i] = int(conn[e + i]);
            check.elements.push_back(el);
        }
    };
    add(mesh.hexes, 8, ElementKind::HEX);
    add(mesh.tets, 4, ElementKind::TET);
    add(mesh.pyramids, 5, ElementKind::PYRAMID);
    return check;
}

WrittenMesh
meshAndReadBack(const DenseImage& image, const MeshParams& params, const std::string& stem,
    InpDialect dialect)
{
    WrittenMesh out;
    const Scan scan = denseToScan(image);
    out.mesh = meshScan(scan, params);
    MeshFileOptions options;
    options.dialect = dialect;
    options.heading = {"test mesh"};
    writeMesh(stem + ".inp", out.mesh, options);
    writeMesh(stem + ".vtu", out.mesh, options);
    out.inp = readInp(stem + ".inp");
    out.vtu = readVtu(stem + ".vtu");
    return out;
}

// Every invariant DESIGN.md §6 asks of `mode`, on both parsed files.
void
expectMeshValid(const WrittenMesh& w, ElementMode mode, const std::string& what)
{
    const bool conformingOrMixed = mode != ElementMode::VOXEL;
    const InvariantReport r = checkMeshInvariants(w.inp.mesh, mode == ElementMode::HEX_TET);
    EXPECT_EQ(r.nonPositiveElements, 0u) << what << ": " << r.firstProblem;
    EXPECT_EQ(r.duplicateNodes, 0u) << what;
    EXPECT_EQ(r.unusedNodes, 0u) << what;
    EXPECT_EQ(r.duplicateElements, 0u) << what;
    if (conformingOrMixed) {
        EXPECT_TRUE(r.ok()) << what << ": " << r.firstProblem;
        EXPECT_EQ(r.transitionFaces, w.mesh.transitionFaces) << what;
        EXPECT_NEAR(r.volume, r.boundaryVolume, 1e-9 * (1 + std::abs(r.volume))) << what;
    }
    // The .vtu holds the same mesh.
    ASSERT_EQ(w.vtu.mesh.nodes.size(), w.inp.mesh.nodes.size()) << what;
    ASSERT_EQ(w.vtu.mesh.elements.size(), w.inp.mesh.elements.size()) << what;
    // Bit-identical but for numbers below 1 whose shortest form needs more than CalculiX's 20
    // characters per field; those keep 14-15 significant digits.
    double worst = 0;
    for (std::size_t n = 0; n < w.vtu.mesh.nodes.size(); ++n)
        for (int a = 0; a < 3; ++a) {
            const double x = w.vtu.mesh.nodes[n][a], y = w.inp.mesh.nodes[n][a];
            if (x != y) worst = std::max(worst, std::abs(x) < 1.0 ? std::abs(x - y) : 1.0);
        }
    EXPECT_LT(worst, 1e-14) << what << ": .vtu and .inp coordinates differ";
    for (std::size_t e = 0; e < w.vtu.mesh.elements.size(); ++e) {
        ASSERT_EQ(w.vtu.mesh.elements[e].nodes, w.inp.mesh.elements[e].nodes) << what;
    }
}

}  // namespace vdbmesh::test
