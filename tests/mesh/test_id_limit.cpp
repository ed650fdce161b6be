// The id limits (id_limit.h): what each output format holds, the mesher's refusal once the
// counts are known (in either mesher), and a limit above the ids' own is the ids' own.
#include "vdbmesh/mesh/id_limit.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/write_mesh.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(IdLimit, EachFormatHoldsItsOwnAndTheMesherRefusesPastIt)
{
    EXPECT_EQ(outputIdLimit("m.inp", InpDialect::ABAQUS).most, 999999999u);
    EXPECT_NE(outputIdLimit("m.inp", InpDialect::ABAQUS).setBy.find("ABAQUS"), std::string::npos);
    for (const char* path : {"m.vtu", "m.msh", "m.stl", "m.ply"})
        EXPECT_EQ(outputIdLimit(path, InpDialect::ABAQUS).most, kMaxMeshIds) << path;
    EXPECT_EQ(outputIdLimit("m.inp", InpDialect::CALCULIX).most, kMaxMeshIds);

    EXPECT_NO_THROW(requireIdsWithin(kMaxMeshIds, kMaxMeshIds, IdLimit{}));
    EXPECT_THROW(requireIdsWithin(kMaxMeshIds + 1, 1, IdLimit{}), UsageError);
    EXPECT_THROW(requireIdsWithin(1, kMaxMeshIds + 1, IdLimit{}), UsageError);
    try {
        requireIdsWithin(1, kMaxMeshIds + 1, IdLimit{std::uint64_t(1) << 40, "a wide format"});
        FAIL() << "a limit above the ids' own is not theirs";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(kMaxMeshIds)), std::string::npos)
            << e.what();
    }

    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {24, 24, 24};
    const Scan scan = denseToScan(makePhantom(p));
    for (ElementMode mode : {ElementMode::HEX_TET, ElementMode::VOXEL}) {
        MeshParams params;
        params.iso = 500;
        params.mode = mode;
        const VolumeMesh mesh = meshScan(scan, params);
        params.idLimit = {mesh.elementCount() - 1, "a test's format"};
        try {
            meshScan(scan, params);
            FAIL() << elementModeName(mode) << ": not refused one element past the limit";
        } catch (const UsageError& e) {
            const std::string text = e.what();
            EXPECT_NE(text.find(std::to_string(mesh.elementCount()) + " elements, more than the " +
                          std::to_string(mesh.elementCount() - 1) + " of a test's format"),
                std::string::npos)
                << text;
        }
        params.idLimit.most = std::max(mesh.nodeCount(), mesh.elementCount());
        EXPECT_EQ(meshScan(scan, params).elementCount(), mesh.elementCount());
    }
}

}  // namespace
}  // namespace vdbmesh::test
