#include "support/mesh_validity.h"

#include "support/mesh_files.h"
#include "support/mesh_invariants.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/write/write_mesh.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace vdbmesh::test {

std::uint64_t
warningsOf(const VolumeMesh& mesh)
{
    const MeshQuality q = measureMeshQuality(cornerMeshOf(mesh), {});
    EXPECT_EQ(q.errors, 0u);
    return q.warnings;
}

// Every invariant docs/design.md §6 asks of `mode`, on both parsed files.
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

void
expectSameBytesForAnyThreadCount(const Scan& scan, const MeshParams& params,
    const ImproveParams& improve, const std::string& dir, const std::string& what)
{
    std::string first;
    for (int threads : {1, 2, 8}) {
        VolumeMesh m;
        tbb::global_control limit(
            tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        tbb::task_arena arena(threads);
        arena.execute([&] { m = meshAndImprove(scan, params, improve); });
        const std::string path = dir + "/threads" + std::to_string(threads) + ".inp";
        MeshFileOptions options;
        options.heading = {"threads must not show"};
        writeMesh(path, m, options);
        if (threads == 1)
            first = readBytes(path);
        else
            EXPECT_TRUE(readBytes(path) == first) << what << ": " << threads << " threads";
    }
}

}  // namespace vdbmesh::test
