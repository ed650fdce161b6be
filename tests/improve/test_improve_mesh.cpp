// The improvement stage (improve_mesh.h): what applies to which mode, the order of its steps
// (beforeRelax sees the warped mesh the relaxation then starts from), and its defaults, which
// are the pipeline's.
#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(ImproveMesh, VoxelModeTakesNeitherWarpNorRelaxation)
{
    EXPECT_NO_THROW(checkImproveParams(ImproveParams{}, ElementMode::VOXEL));  // default: off
    ImproveParams warp;
    warp.warpAlpha = 0.25;
    EXPECT_THROW(checkImproveParams(warp, ElementMode::VOXEL), ParameterError);
    EXPECT_NO_THROW(checkImproveParams(warp, ElementMode::TET));
    ImproveParams relax;
    relax.relaxPasses = 1;
    EXPECT_THROW(checkImproveParams(relax, ElementMode::VOXEL), ParameterError);
    relax.relaxPasses = kMaxRelaxPasses + 1;
    EXPECT_THROW(checkImproveParams(relax, ElementMode::TET), ParameterError);
}

TEST(ImproveMesh, StepsRunInOrderWithThePipelineDefaults)
{
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {40, 40, 30};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    MeshParams mesher;
    mesher.iso = 150;
    mesher.mode = ElementMode::HEX_TET;
    const VolumeMesh plain = meshScan(scan, mesher);

    ImproveParams warpOnly;
    warpOnly.warpAlpha = 0.25;
    warpOnly.relaxPasses = 0;
    VolumeMesh warped = plain;
    const ImproveReport w = improveMesh(warped, scan.geometry, mesher.mode, warpOnly);
    EXPECT_GT(w.warp.moves, 0u);
    EXPECT_EQ(w.relax.passes, 0u);
    EXPECT_LT(warped.nodeCount(), plain.nodeCount());

    ImproveParams both = warpOnly;
    both.relaxPasses = std::nullopt;  // the default passes
    VolumeMesh relaxed = plain;
    std::vector<double> seen;
    const ImproveReport r = improveMesh(relaxed, scan.geometry, mesher.mode, both, {},
        [&](const VolumeMesh& m) { seen = m.nodes; });
    EXPECT_GT(r.relax.passes, 0u);
    EXPECT_LE(r.relax.passes, std::uint64_t(kDefaultRelaxPasses));
    EXPECT_GT(r.relax.splitHexes, 0u);  // hex-tet: hexes at warning corners split first
    EXPECT_GT(r.relax.moves, 0u);
    // beforeRelax saw the split and warped mesh: its nodes, not yet moved, as many as after.
    EXPECT_EQ(seen.size(), relaxed.nodes.size());
    EXPECT_NE(seen, relaxed.nodes);
    // Defaults are the pipeline's: relaxation on, warp off, for every cell mode.
    EXPECT_EQ(ImproveParams{}.passes(ElementMode::TET),
        PipelineParams{}.improve.passes(ElementMode::TET));
    EXPECT_EQ(ImproveParams{}.warpAlpha, PipelineParams{}.improve.warpAlpha);
    EXPECT_EQ(ImproveParams{}.passes(ElementMode::VOXEL), 0);
}

}  // namespace
}  // namespace vdbmesh::test
