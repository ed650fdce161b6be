#include "support/stream_match.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/read/stream_scan.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {

namespace {

void
expectSameParts(const std::vector<PrepareReport::Part>& a,
    const std::vector<PrepareReport::Part>& b, const std::string& what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].voxels, b[i].voxels) << what << " " << i;
        EXPECT_EQ(a[i].worldPoint, b[i].worldPoint) << what << " " << i;
    }
}

}  // namespace

void
expectStreamMatchesDense(
    const std::string& path, const PrepareParams& params, const std::string& what, bool bySlices)
{
    std::string description;
    DenseImage image = readInputImage(path, {}, &description);
    const PrepareReport denseReport = prepareField(image, params);
    const Scan dense = denseToScan(image);
    ASSERT_TRUE(canStreamScan(path)) << what;
    const StreamedScan streamed = streamScan(path, params);
    EXPECT_EQ(streamed.description, description) << what;
    EXPECT_EQ(streamed.readWhole, !bySlices) << what << ": read whole or slice by slice";

    EXPECT_EQ(streamed.scan.indexBox, dense.indexBox) << what;
    EXPECT_EQ(streamed.scan.geometry.origin, dense.geometry.origin) << what;
    EXPECT_EQ(streamed.scan.geometry.spacing, dense.geometry.spacing) << what;
    EXPECT_EQ(streamed.scan.geometry.direction, dense.geometry.direction) << what;
    EXPECT_EQ(streamed.scan.grid->transform(), dense.grid->transform()) << what;
    EXPECT_EQ(streamed.scan.grid->background(), dense.grid->background()) << what;
    expectSameParts(streamed.report.components, denseReport.components, what + " components");
    expectSameParts(streamed.report.cavities, denseReport.cavities, what + " cavities");
    EXPECT_EQ(streamed.report.removedVoxels, denseReport.removedVoxels) << what;
    EXPECT_EQ(streamed.report.filledVoxels, denseReport.filledVoxels) << what;

    // Every voxel next to an inside voxel (after the clean-up) reads the same; the others read
    // below iso in both.
    const auto& d = image.dims;
    auto acc = streamed.scan.grid->getConstAccessor();
    std::size_t differing = 0, compared = 0;
    for (int k = 0; k < d[2]; ++k) {
        for (int j = 0; j < d[1]; ++j) {
            for (int i = 0; i < d[0]; ++i) {
                bool near = false;
                for (int dk = -1; dk <= 1 && !near; ++dk)
                    for (int dj = -1; dj <= 1 && !near; ++dj)
                        for (int di = -1; di <= 1 && !near; ++di) {
                            const int a = i + di, b = j + dj, c = k + dk;
                            if (a < 0 || b < 0 || c < 0 || a >= d[0] || b >= d[1] || c >= d[2])
                                continue;
                            near = double(image.values[image.index(a, b, c)]) >= params.iso;
                        }
                const float got = acc.getValue(openvdb::Coord(i, j, k)),
                            want = image.values[image.index(i, j, k)];
                if (near) {
                    ++compared;
                    differing += got != want;
                } else {
                    differing += double(got) >= params.iso;
                }
            }
        }
    }
    EXPECT_EQ(differing, 0u) << what;
    EXPECT_GT(compared, 100u) << what << ": the volume has almost no bone";

    for (ElementMode mode : {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET}) {
        MeshParams mp;
        mp.iso = params.iso;
        mp.mode = mode;
        const VolumeMesh a = meshScan(streamed.scan, mp), b = meshScan(dense, mp);
        EXPECT_GT(a.elementCount(), 0u) << what;
        EXPECT_EQ(a.nodes, b.nodes) << what;
        EXPECT_EQ(a.hexes, b.hexes) << what;
        EXPECT_EQ(a.tets, b.tets) << what;
        EXPECT_EQ(a.pyramids, b.pyramids) << what;
    }
}

std::vector<PrepareParams>
cleanUpVariants(double iso)
{
    std::vector<PrepareParams> variants(5);
    for (auto& p : variants) p.iso = iso, p.minVolumeMm3 = 0;  // variant 0: no clean-up
    variants[1].minVolumeMm3 = 20;
    variants[2].keepLargest = true;
    variants[3].fillCavities = true;
    variants[4].fillCavities = true, variants[4].minVolumeMm3 = 5;
    return variants;
}

}  // namespace vdbmesh::test
