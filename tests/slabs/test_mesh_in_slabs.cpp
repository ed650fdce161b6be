// Slab by slab (mesh_in_slabs.h, docs/design.md §10): for any number of slabs, the mesher and
// the improvement give the mesh of the whole run, array by array, the same counts, quality
// summary and boundary faces; the ghost layers are what makes it so; the plan covers every layer once.
#include "slabs/slab_plan.h"

#include "support/mesh_pipeline.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/slabs/mesh_in_slabs.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdbmesh::test {
namespace {

void
expectSameMesh(const VolumeMesh& a, const VolumeMesh& b, const std::string& what)
{
    EXPECT_EQ(a.cornerNodes, b.cornerNodes) << what;
    EXPECT_EQ(a.edgeNodes, b.edgeNodes) << what;
    EXPECT_EQ(a.centreNodes, b.centreNodes) << what;
    EXPECT_TRUE(a.nodes == b.nodes) << what << ": node positions";
    EXPECT_TRUE(a.hexes == b.hexes) << what << ": hexes";
    EXPECT_TRUE(a.tets == b.tets) << what << ": tets";
    EXPECT_TRUE(a.pyramids == b.pyramids) << what << ": pyramids";
    EXPECT_TRUE(a.hexCase == b.hexCase && a.tetCase == b.tetCase && a.pyramidCase == b.pyramidCase)
        << what << ": cases";
    EXPECT_EQ(a.transitionFaces, b.transitionFaces) << what;
    ASSERT_EQ(a.layerEnds.size(), b.layerEnds.size()) << what;
    for (std::size_t l = 0; l < a.layerEnds.size(); ++l) {
        EXPECT_EQ(a.layerEnds[l].hexes, b.layerEnds[l].hexes) << what << ", layer " << l;
        EXPECT_EQ(a.layerEnds[l].tets, b.layerEnds[l].tets) << what << ", layer " << l;
        EXPECT_EQ(a.layerEnds[l].pyramids, b.layerEnds[l].pyramids) << what << ", layer " << l;
    }
}

void
expectSameCounts(const NodeRelaxReport& a, const NodeRelaxReport& b, const std::string& what)
{
    EXPECT_EQ(a.passes, b.passes) << what;
    EXPECT_EQ(a.splitHexes, b.splitHexes) << what;
    EXPECT_EQ(a.candidates, b.candidates) << what;
    EXPECT_EQ(a.moves, b.moves) << what;
    EXPECT_EQ(a.boundaryMoves, b.boundaryMoves) << what;
}

Scan
phantomScan(PhantomShape shape, std::array<int, 3> dims)
{
    PhantomParams p;
    p.shape = shape;
    p.dims = dims;
    p.noise = 40;
    return denseToScan(makePhantom(p));
}

TEST(MeshInSlabs, SameMeshAndCountsAsWholeForAnySlabCount)
{
    struct Case
    {
        const char* name;
        Scan scan;
        std::vector<ElementMode> modes;
        std::vector<int> slabs;
    };
    // Tall enough for seven slabs of two or more leaf layers beside ghosts of four; every mode
    // the relaxation acts on on the spine, the default one on a trabecular core.
    const Case cases[] = {
        {"spine", phantomScan(PhantomShape::SPINE, {40, 40, 176}),
            {ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET}, {2, 7}},
        {"trabecular", phantomScan(PhantomShape::TRABECULAR, {40, 40, 112}), {ElementMode::HEX_TET},
            {1, 3}}};
    for (const Case& c : cases) {
        for (ElementMode mode : c.modes) {
            MeshParams params;
            params.iso = 150;
            params.mode = mode;
            const ImproveParams improve;
            ImproveReport whole;
            const VolumeMesh expected = meshAndImprove(c.scan, params, improve, &whole);
            ASSERT_GT(whole.relax.moves, 0u) << c.name << ": a case the relaxation acts on";
            const MeshQuality quality = measureMeshQuality(expected);
            if (mode == ElementMode::HEX_TET) {
                ASSERT_GT(quality.transitionFaces, 0u) << c.name << ": faces the census must see";
            }
            const std::vector<ElementFace> boundary = boundaryFaces(expected);
            SlabSummaries summaries;
            summaries.quality = true;
            summaries.boundaryFaces = true;
            for (int slabs : c.slabs) {
                const std::string what = std::string(c.name) + ", " + elementModeName(mode) + ", " +
                    std::to_string(slabs) + " slabs";
                const SlabbedMesh sliced =
                    meshInSlabs(c.scan, params, improve, slabs, {}, -1, summaries);
                EXPECT_EQ(sliced.slabs, slabs) << what;
                expectSameMesh(sliced.mesh, expected, what);
                expectSameCounts(sliced.improved.relax, whole.relax, what);
                ASSERT_TRUE(sliced.quality) << what;
                EXPECT_EQ(qualityJson(*sliced.quality).dump(), qualityJson(quality).dump())
                    << what << ": quality";
                ASSERT_TRUE(sliced.boundaryFaces) << what;
                EXPECT_TRUE(std::equal(boundary.begin(), boundary.end(),
                    sliced.boundaryFaces->begin(), sliced.boundaryFaces->end(),
                    [](const ElementFace& a, const ElementFace& b) {
                        return a.element == b.element && a.face == b.face;
                    }))
                    << what << ": boundary faces";
            }
        }
    }
}

// Without ghost layers a slab's relaxation sees its cut as boundary and its neighbours' nodes
// not at all: the owned nodes near the cut end elsewhere. With the ghost depth the passes need
// (ghostCells), as the whole run.
TEST(MeshInSlabs, GhostLayersAreWhatKeepsTheOwnedNodesAsWhole)
{
    const Scan scan = phantomScan(PhantomShape::SPINE, {48, 48, 200});
    MeshParams params;
    params.iso = 150;
    const ImproveParams improve;
    const VolumeMesh expected = meshAndImprove(scan, params, improve);
    const SlabbedMesh bare = meshInSlabs(scan, params, improve, 4, {}, 0);
    EXPECT_EQ(bare.ghostCells, 0);
    EXPECT_FALSE(bare.mesh.nodes == expected.nodes && bare.mesh.tets == expected.tets)
        << "no ghost layers, yet the same mesh: the case does not test the ghosts";
    const SlabbedMesh ghosted = meshInSlabs(scan, params, improve, 4);
    EXPECT_EQ(ghosted.ghostCells, 32) << "3 passes: 8 cells each and 2 at the cut, in whole layers";
    expectSameMesh(ghosted.mesh, expected, "4 slabs with their ghosts");
}

// The bound behind the ghost depth (ghostCells): a difference in one z plane of nodes travels
// at most 8 cells a pass along z through the split and the relaxation. The lattice corners of
// one plane are moved by a hair (a millionth of a voxel); every node that ends elsewhere than
// without that must own a voxel within the bound of the plane.
TEST(MeshInSlabs, ADifferenceTravelsNoFurtherThanTheGhostDepth)
{
    for (auto shape : {PhantomShape::SPINE, PhantomShape::TRABECULAR}) {
        const Scan scan = phantomScan(shape, {40, 40, 96});
        MeshParams params;
        params.iso = 150;
        const VolumeMesh meshed = meshScan(scan, params);
        const auto zOf = [&](std::uint64_t v) {  // the owning voxel's z (edge nodes: lower end)
            const auto q = scan.geometry.worldToIndex(
                {meshed.nodes[3 * v], meshed.nodes[3 * v + 1], meshed.nodes[3 * v + 2]});
            return v < meshed.cornerNodes ? std::llround(q[2]) : std::llround(std::floor(q[2]));
        };
        const long long plane = 48;
        VolumeMesh touched = meshed;
        for (std::uint64_t v = 0; v < meshed.cornerNodes; ++v) {
            if (zOf(v) == plane) touched.nodes[3 * v] += 1e-6 * scan.geometry.spacing[0];
        }
        for (int passes : {1, 3}) {
            ImproveParams improve;
            improve.relaxPasses = passes;
            VolumeMesh a = meshed, b = touched;
            improveMesh(a, scan.geometry, params.mode, improve);
            improveMesh(b, scan.geometry, params.mode, improve);
            long long reach = -1;
            std::uint64_t differing = 0;
            for (std::uint64_t v = 0; v < a.nodeCount(); ++v) {
                const bool same = a.nodes[3 * v] == b.nodes[3 * v] &&
                    a.nodes[3 * v + 1] == b.nodes[3 * v + 1] &&
                    a.nodes[3 * v + 2] == b.nodes[3 * v + 2];
                const bool wasTouched = touched.nodes[3 * v] != meshed.nodes[3 * v];
                if (same || wasTouched) continue;
                ++differing;
                reach = std::max(reach, std::llabs(zOf(v) - plane));
            }
            EXPECT_GT(differing, 0u) << "the hair moved nothing: the case does not test the bound";
            EXPECT_LE(reach, detail::ghostCells(passes) - 2)
                << passes << " passes: a difference travelled " << reach << " cells";
            RecordProperty(std::string(shape == PhantomShape::SPINE ? "spine" : "trabecular") +
                    "_reach_cells_" + std::to_string(passes) + "_passes",
                int(reach));
        }
    }
}

// Order 2 comes after the slabs: their summary names the types as the elevated mesh's does.
TEST(MeshInSlabs, QualityNamesTheTypesAsOrderTwoWritesThem)
{
    const Scan scan = phantomScan(PhantomShape::VERTEBRA, {32, 32, 64});
    MeshParams params;
    params.iso = 150;
    const ImproveParams improve;
    VolumeMesh expected = meshAndImprove(scan, params, improve, nullptr);
    elevateToQuadratic(expected);
    SlabSummaries summaries;
    summaries.quality = true;
    summaries.quadratic = true;
    const SlabbedMesh sliced = meshInSlabs(scan, params, improve, 3, {}, -1, summaries);
    EXPECT_EQ(sliced.slabs, 3);
    ASSERT_TRUE(sliced.quality);
    EXPECT_EQ(
        qualityJson(*sliced.quality).dump(), qualityJson(measureMeshQuality(expected)).dump());
}

TEST(MeshInSlabs, RefusesVoxelModeAndTheWarp)
{
    const Scan scan = phantomScan(PhantomShape::VERTEBRA, {24, 24, 24});
    MeshParams params;
    params.iso = 150;
    ImproveParams improve;
    EXPECT_NO_THROW(meshInSlabs(scan, params, improve, 2));
    improve.warpAlpha = 0.2;
    EXPECT_THROW(meshInSlabs(scan, params, improve, 2), std::invalid_argument);
    params.mode = ElementMode::VOXEL;
    EXPECT_THROW(meshInSlabs(scan, params, ImproveParams{}, 2), std::invalid_argument);
    EXPECT_THROW(checkSlabs(kMaxSlabs + 1), ParameterError);
    EXPECT_THROW(checkSlabs(-1), ParameterError);
}

// Every layer in exactly one slab, in order; no more slabs than asked or than layers; and
// each slab's elements within one layer of an even share.
TEST(SlabPlan, CoversEveryLayerOnceWithAboutEvenShares)
{
    std::vector<detail::LeafLayer> layers;
    std::uint64_t total = 0, largest = 0;
    for (int i = 0; i < 40; ++i) {
        const std::uint64_t elements = std::uint64_t((i * 7919) % 97 + (i % 5 == 0 ? 0 : 3));
        layers.push_back({8 * i - 64, elements});
        total += elements;
        largest = std::max(largest, elements);
    }
    for (int count : {1, 2, 3, 7, 40, 100}) {
        const auto slabs = detail::planSlabs(layers, count);
        ASSERT_FALSE(slabs.empty());
        EXPECT_LE(int(slabs.size()), std::min(count, 40)) << count;
        if (count <= 7) {
            EXPECT_EQ(int(slabs.size()), count);
        }
        EXPECT_EQ(slabs.front().zBegin, layers.front().z);
        EXPECT_EQ(slabs.back().zEnd, layers.back().z + 8);
        for (std::size_t s = 0; s < slabs.size(); ++s) {
            EXPECT_LT(slabs[s].zBegin, slabs[s].zEnd) << count;
            if (s > 0) {
                EXPECT_EQ(slabs[s].zBegin, slabs[s - 1].zEnd) << count;
            }
            std::uint64_t held = 0;
            for (const auto& l : layers)
                held += l.z >= slabs[s].zBegin && l.z < slabs[s].zEnd ? l.elements : 0;
            if (s + 1 < slabs.size()) {
                EXPECT_LE(double(held), double(total) / double(count) + double(largest))
                    << count << " slabs, slab " << s;
            }
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
