// The relaxation on the threads (node_relax.h, DESIGN §9): colour by colour, each colour's
// nodes in parallel against the same state, so the output is the same bytes for any thread
// count, in every mode it relaxes, with and without the warp before it. A file of its own: the
// TSan tree builds the test files of the parallel stages only (tests/CMakeLists.txt).
#include "support/mesh_validity.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <string>

namespace vdbmesh::test {
namespace {

TEST(NodeRelax, OutputIsByteIdenticalForAnyThreadCount)
{
    TempDir dir;
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = {64, 64, 64};
    p.noise = 40;
    const Scan scan = denseToScan(makePhantom(p));
    // Every mode, with the default improvement and with the warp before it (whose merged
    // nodes take their lattice points' colours).
    for (ElementMode mode :
        {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}) {
        for (const double warp : {0.0, 0.25}) {
            MeshParams params;
            params.iso = 150;
            params.mode = mode;
            ImproveParams improve;
            improve.warpAlpha = warp;
            improve.relaxPasses = 3;
            expectSameBytesForAnyThreadCount(scan, params, improve, dir.path().string(),
                std::string(elementModeName(mode)) + (warp > 0 ? " with the warp" : ""));
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
