// The run's report (pipeline_report.h): what it says of the input, the options and the counts
// is what the run had, and the relaxation's counts are the improvement's.
#include "vdbmesh/pipeline/pipeline_report.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/vdbmesh.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(PipelineReport, SaysWhatTheRunHad)
{
    PhantomParams p;
    p.dims = {40, 40, 30};
    p.noise = 40;
    PipelineParams params;
    params.prepare.iso = 150;
    params.mesh.sdf = 0.8;
    const PipelineResult r = meshImage(makePhantom(p), "phantom.nii", params);
    const nlohmann::json report = pipelineReport(r, params, "out.inp");
    EXPECT_EQ(report["tool"], "vdbmesh");
    EXPECT_EQ(report["input"]["path"], "phantom.nii");
    EXPECT_EQ(report["input"]["dims"], nlohmann::json({40, 40, 30}));
    EXPECT_EQ(report["options"]["iso"], 150.0);
    EXPECT_EQ(report["options"]["sdf"], 0.8);
    EXPECT_EQ(report["options"]["mode"], "hex-tet");
    EXPECT_EQ(report["options"]["relax"], kDefaultRelaxPasses);
    EXPECT_EQ(report["counts"]["nodes"], r.mesh.nodeCount());
    EXPECT_EQ(report["counts"]["elements"], r.mesh.elementCount());
    EXPECT_EQ(report["counts"]["hexes"], r.mesh.hexCount());
    EXPECT_EQ(report["counts"]["relax"]["passes"], r.relax.passes);
    EXPECT_GT(report["counts"]["relax"]["passes"].get<int>(), 0);
    EXPECT_EQ(report["counts"]["relax"]["split_hexes"], r.relax.splitHexes);
}

}  // namespace
}  // namespace vdbmesh::test
