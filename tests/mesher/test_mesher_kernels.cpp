// The mesher's kernels one by one at tiny sizes (mesher_kernels.h): one inside voxel, two
// voxels across a leaf border, a full 8^3 leaf, the same leaf as a constant tile, and an object
// that touches the scan's border. Each asserts the exact counts of classify, the id ranges,
// the node ids and positions of number, and the elements of emit.
#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"

#include "mesher/mesher_kernels.h"

#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/read/scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

namespace vdbmesh::test {
namespace {

using openvdb::Coord;

// What every kernel gave, in order.
struct KernelRun
{
    std::vector<Coord> leafOrigins;
    std::vector<detail::LeafCounts> counts;
    detail::IdRanges ranges;
    VolumeMesh mesh;
};

KernelRun
runKernels(const Scan& scan, double iso, double sdf, ElementMode mode)
{
    KernelRun run;
    auto inside = buildInsideMask(scan.grid->tree(), iso, scan.indexBox);
    const openvdb::MaskTree::Ptr cellMask = buildCellMask(*inside);
    const detail::CellMaskManager cells(*cellMask);
    for (std::size_t i = 0; i < cells.leafCount(); ++i)
        run.leafOrigins.push_back(cells.leaf(i).origin());
    const detail::LeafPassInput in{scan.grid->tree(), cells, iso, Progress{}, nullptr};
    const detail::CaseInfos cases = detail::caseInfos(mode);
    run.counts = detail::classifyCells(in, mode, cases);
    run.ranges = detail::idRanges(run.counts, run.leafOrigins);
    run.mesh = detail::allocateMesh(run.ranges);
    const auto ids =
        detail::numberNodes(in, *cellMask, sdf, cases, run.ranges, scan.geometry, run.mesh);
    detail::emitElements(in, mode, cases, run.ranges, *ids, false, run.mesh);
    return run;
}

// The cell counts by definition: each cell's case from `inside` over a box of lower corners,
// its elements from the table, its owned nodes (corner 0 and the crossing edges from it).
detail::LeafCounts
expectedTotals(const std::function<bool(int, int, int)>& inside, const openvdb::CoordBBox& cellBox,
    ElementMode mode)
{
    detail::LeafCounts n;
    const CellTableMode table = mode == ElementMode::HEX_PYRAMID_TET
        ? CellTableMode::HEX_PYRAMID_TET
        : CellTableMode::HEX_TET;
    for (auto it = cellBox.begin(); it; ++it) {
        const Coord c = *it;
        unsigned cs = 0;
        for (int k = 0; k < 8; ++k) {
            const auto o = cornerOffset(k);
            cs |= unsigned(inside(c.x() + o[0], c.y() + o[1], c.z() + o[2])) << k;
        }
        if (cs == 0) continue;
        const bool in0 = inside(c.x(), c.y(), c.z());
        n.corners += in0;
        n.edges += (in0 != inside(c.x() + 1, c.y(), c.z())) +
            (in0 != inside(c.x(), c.y() + 1, c.z())) + (in0 != inside(c.x(), c.y(), c.z() + 1));
        if (cs == 255) {
            (mode == ElementMode::TET ? n.tets : n.hexes) += mode == ElementMode::TET ? 6 : 1;
            continue;
        }
        const CellCaseElements e = cellCaseElements(table, cs);
        n.tets += e.tets.size();
        n.pyramids += e.pyramids.size();
    }
    return n;
}

void
expectTotals(const detail::LeafCounts& got, const detail::LeafCounts& want, const char* what)
{
    EXPECT_EQ(got.corners, want.corners) << what;
    EXPECT_EQ(got.edges, want.edges) << what;
    EXPECT_EQ(got.hexes, want.hexes) << what;
    EXPECT_EQ(got.tets, want.tets) << what;
    EXPECT_EQ(got.pyramids, want.pyramids) << what;
}

// The mesh as an unordered set of sorted connectivity rows, and the full invariant check.
void
expectValidAndSameAsMeshScan(const KernelRun& run, const Scan& scan, const MeshParams& params)
{
    const VolumeMesh viaMeshScan = meshScan(scan, params);
    EXPECT_EQ(run.mesh.nodes, viaMeshScan.nodes);
    EXPECT_EQ(run.mesh.hexes, viaMeshScan.hexes);
    EXPECT_EQ(run.mesh.tets, viaMeshScan.tets);
    EXPECT_EQ(run.mesh.pyramids, viaMeshScan.pyramids);
    const InvariantReport r =
        checkMeshInvariants(toCheckMesh(run.mesh), params.mode == ElementMode::HEX_TET);
    EXPECT_TRUE(r.ok()) << r.firstProblem;
    EXPECT_EQ(r.boundaryShells, 1u);
}

Scan
sparseScan(const std::vector<Coord>& insideVoxels, const openvdb::CoordBBox& box)
{
    Scan scan;
    scan.grid = openvdb::FloatGrid::create(0.0f);
    for (const Coord& c : insideVoxels) scan.grid->tree().setValue(c, 1.0f);
    scan.indexBox = box;
    return scan;
}

TEST(MesherKernels, OneInsideVoxel)
{
    const Scan scan = sparseScan({Coord(0, 0, 0)}, openvdb::CoordBBox(Coord(-4), Coord(4)));
    // iso 0.25 between 1 and 0: every edge node sits 0.75 of its edge from the voxel.
    const KernelRun run = runKernels(scan, 0.25, 1.0, ElementMode::HEX_TET);
    // The 27 cells around the voxel (the cell mask) lie in 8 leaves, in OpenVDB's order:
    // origins lexicographic in (x, y, z).
    const std::vector<Coord> origins = {Coord(-8, -8, -8), Coord(-8, -8, 0), Coord(-8, 0, -8),
        Coord(-8, 0, 0), Coord(0, -8, -8), Coord(0, -8, 0), Coord(0, 0, -8), Coord(0, 0, 0)};
    ASSERT_EQ(run.leafOrigins, origins);
    // Each leaf holds one cut cell, with one tet; the leaf with the voxel owns its corner and
    // its +x, +y, +z edges; the leaves below it along one axis own that axis' edge into it.
    const std::uint64_t edges[8] = {0, 0, 0, 1, 0, 1, 1, 3};
    for (std::size_t l = 0; l < 8; ++l) {
        EXPECT_EQ(run.counts[l].corners, l == 7 ? 1u : 0u) << l;
        EXPECT_EQ(run.counts[l].edges, edges[l]) << l;
        EXPECT_EQ(run.counts[l].tets, 1u) << l;
        EXPECT_EQ(run.counts[l].hexes + run.counts[l].pyramids + run.counts[l].centres, 0u);
        EXPECT_EQ(run.counts[l].transitions, 0u);
    }
    // Ids follow the leaves in slab-major order (z, then y, then x of the origin).
    const std::size_t slabMajor[8] = {0, 4, 2, 6, 1, 5, 3, 7};
    EXPECT_EQ(run.ranges.base[7].edges, 3u);  // exclusive: the three single edges before it
    EXPECT_EQ(run.ranges.base[6].edges, 0u);  // the z edge's leaf (0, 0, -8) comes first
    EXPECT_EQ(run.ranges.nodes(), 7u);
    // Node 0 the corner; 1-3 the edges from (0,0,-1), (0,-1,0), (-1,0,0); 4-6 the voxel's own.
    const std::vector<double> nodes = {
        0, 0, 0, 0, 0, -0.75, 0, -0.75, 0, -0.75, 0, 0, 0.75, 0, 0, 0, 0.75, 0, 0, 0, 0.75};
    EXPECT_EQ(run.mesh.nodes, nodes);
    // Tet k belongs to the cell of leaf slabMajor[k], whose corner (-cx) + 2 (-cy) + 4 (-cz)
    // is the voxel; the cell's edge nodes are the voxel's own on the axes it is not below.
    ASSERT_EQ(run.mesh.tets.size(), 32u);
    for (std::size_t k = 0; k < 8; ++k) {
        const Coord o = origins[slabMajor[k]];
        const Coord c(o.x() < 0 ? -1 : 0, o.y() < 0 ? -1 : 0, o.z() < 0 ? -1 : 0);
        const unsigned corner = unsigned(-c.x() + 2 * -c.y() + 4 * -c.z());
        EXPECT_EQ(run.mesh.tetCase[k], 1u << corner) << k;
        const std::set<std::uint32_t> want = {
            0, c.x() < 0 ? 3u : 4u, c.y() < 0 ? 2u : 5u, c.z() < 0 ? 1u : 6u};
        const std::set<std::uint32_t> got(
            run.mesh.tets.begin() + 4 * long(k), run.mesh.tets.begin() + 4 * long(k) + 4);
        EXPECT_EQ(got, want) << k;
    }
    // Two layers of leaves (z -8 and 0), four tets each.
    ASSERT_EQ(run.mesh.layerEnds.size(), 2u);
    EXPECT_EQ(run.mesh.layerEnds[0].tets, 4u);
    EXPECT_EQ(run.mesh.layerEnds[1].tets, 8u);
    MeshParams params;
    params.iso = 0.25;
    expectValidAndSameAsMeshScan(run, scan, params);
}

TEST(MesherKernels, TwoVoxelsAcrossALeafBorder)
{
    // (7,0,0) in leaf x 0..7, (8,0,0) in the next: a cell of the first leaf reads the second's
    // voxel through its halo.
    const Scan scan =
        sparseScan({Coord(7, 0, 0), Coord(8, 0, 0)}, openvdb::CoordBBox(Coord(-4), Coord(20)));
    auto inside = [](int x, int y, int z) { return y == 0 && z == 0 && (x == 7 || x == 8); };
    for (ElementMode mode :
        {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}) {
        const KernelRun run = runKernels(scan, 0.5, 1.0, mode);
        const detail::LeafCounts want =
            expectedTotals(inside, openvdb::CoordBBox(Coord(6, -1, -1), Coord(8, 0, 0)), mode);
        EXPECT_EQ(want.corners, 2u);
        EXPECT_EQ(want.edges, 10u);  // 12 neighbour pairs but the one between the two
        expectTotals(run.ranges.total, want, elementModeName(mode));
        // Cells x 6 and 7 in the leaves at x 0, cells x 8 in those at x 8: 4 y-z leaves each.
        ASSERT_EQ(run.leafOrigins.size(), 8u);
        std::uint64_t cornersLow = 0, cornersHigh = 0;
        for (std::size_t l = 0; l < 8; ++l)
            (run.leafOrigins[l].x() == 0 ? cornersLow : cornersHigh) += run.counts[l].corners;
        EXPECT_EQ(cornersLow, 1u);
        EXPECT_EQ(cornersHigh, 1u);
        // The edge node between (8,0,0) and (9,0,0) is 0.5 past voxel 8; none lies between 7
        // and 8; the two corners come first, in leaf order.
        EXPECT_EQ(std::vector<double>(run.mesh.nodes.begin(), run.mesh.nodes.begin() + 6),
            (std::vector<double>{7, 0, 0, 8, 0, 0}));
        for (std::uint64_t v = 2; v < 2 + run.mesh.edgeNodes; ++v)
            EXPECT_FALSE(run.mesh.nodes[3 * v] > 7 && run.mesh.nodes[3 * v] < 8) << v;
        MeshParams params;
        params.iso = 0.5;
        params.mode = mode;
        expectValidAndSameAsMeshScan(run, scan, params);
    }
}

std::vector<Coord>
fullLeaf()
{
    std::vector<Coord> voxels;
    for (auto it = openvdb::CoordBBox(Coord(0), Coord(7)).begin(); it; ++it) voxels.push_back(*it);
    return voxels;
}

bool
inFullLeaf(int x, int y, int z)
{
    return x >= 0 && y >= 0 && z >= 0 && x <= 7 && y <= 7 && z <= 7;
}

void
expectFullLeafMesh(const Scan& scan, const char* what)
{
    for (ElementMode mode :
        {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}) {
        const KernelRun run = runKernels(scan, 0.5, 1.0, mode);
        const detail::LeafCounts want =
            expectedTotals(inFullLeaf, openvdb::CoordBBox(Coord(-1), Coord(7)), mode);
        EXPECT_EQ(want.corners, 512u);
        EXPECT_EQ(want.edges, 384u);  // the 8^3 block's 6 x 64 boundary faces
        EXPECT_EQ(want.hexes, mode == ElementMode::TET ? 0u : 343u);
        expectTotals(run.ranges.total, want, what);
        // The cell mask (cells -1..8, the extra ones empty) spans 27 leaves. The leaf at the
        // origin owns every corner, the 343 inner cells and the edges out of its upper faces;
        // the 192 others belong to the leaves below.
        ASSERT_EQ(run.leafOrigins.size(), 27u) << what;
        const auto at = std::find(run.leafOrigins.begin(), run.leafOrigins.end(), Coord(0));
        ASSERT_NE(at, run.leafOrigins.end());
        const detail::LeafCounts& own = run.counts[std::size_t(at - run.leafOrigins.begin())];
        EXPECT_EQ(own.corners, 512u) << what;
        EXPECT_EQ(own.edges, 192u) << what;
        EXPECT_EQ(own.hexes, mode == ElementMode::TET ? 0u : 343u) << what;
        // Hex-tet: each face of the 7^3 hex block toward a cut cell is a transition face.
        EXPECT_EQ(run.ranges.total.transitions, mode == ElementMode::HEX_TET ? 294u : 0u) << what;
        MeshParams params;
        params.iso = 0.5;
        params.mode = mode;
        expectValidAndSameAsMeshScan(run, scan, params);
        EXPECT_EQ(run.mesh.transitionFaces, run.ranges.total.transitions);
    }
}

TEST(MesherKernels, FullLeaf)
{
    expectFullLeafMesh(
        sparseScan(fullLeaf(), openvdb::CoordBBox(Coord(-8), Coord(15))), "full 8^3 leaf");
}

TEST(MesherKernels, ConstantTileMeshesAsTheSameLeaf)
{
    Scan tile;
    tile.grid = openvdb::FloatGrid::create(0.0f);
    tile.grid->tree().addTile(1, Coord(0), 1.0f, true);  // one 8^3 tile, no leaf
    ASSERT_EQ(tile.grid->tree().leafCount(), 0u);
    tile.indexBox = openvdb::CoordBBox(Coord(-8), Coord(15));
    expectFullLeafMesh(tile, "8^3 tile");
    const Scan leaf = sparseScan(fullLeaf(), tile.indexBox);
    EXPECT_EQ(runKernels(tile, 0.5, 0.6, ElementMode::HEX_TET).mesh.nodes,
        runKernels(leaf, 0.5, 0.6, ElementMode::HEX_TET).mesh.nodes);
}

TEST(MesherKernels, ObjectTouchingTheScanBorderIsClosed)
{
    // A 4 x 3 x 3 image inside but for its last x slice: the object fills the scan to five of
    // its six faces, and the background beyond them closes it.
    DenseImage image;
    image.dims = {4, 3, 3};
    image.values.assign(image.voxelCount(), 1.0f);
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 3; ++y) image.values[image.index(3, y, z)] = 0.0f;
    const Scan scan = denseToScan(image);
    auto inside = [](int x, int y, int z) {
        return x >= 0 && y >= 0 && z >= 0 && x <= 2 && y <= 2 && z <= 2;
    };
    const KernelRun run = runKernels(scan, 0.5, 1.0, ElementMode::HEX_TET);
    const detail::LeafCounts want =
        expectedTotals(inside, openvdb::CoordBBox(Coord(-1), Coord(2)), ElementMode::HEX_TET);
    EXPECT_EQ(want.corners, 27u);
    EXPECT_EQ(want.edges, 54u);
    EXPECT_EQ(want.hexes, 8u);
    expectTotals(run.ranges.total, want, "border");
    // Every edge node sits at its edge's midpoint (values 1 and 0, iso 0.5), half a voxel
    // outside the object's voxels.
    for (std::uint64_t v = run.mesh.cornerNodes; v < run.mesh.cornerNodes + run.mesh.edgeNodes;
         ++v) {
        int halves = 0;
        for (int a = 0; a < 3; ++a) {
            const double p = run.mesh.nodes[3 * v + a];
            EXPECT_TRUE(p == -0.5 || p == 2.5 || p == 0 || p == 1 || p == 2) << v << " " << p;
            halves += p == -0.5 || p == 2.5;
        }
        EXPECT_EQ(halves, 1) << v;
    }
    MeshParams params;
    params.iso = 0.5;
    expectValidAndSameAsMeshScan(run, scan, params);
}

}  // namespace
}  // namespace vdbmesh::test
