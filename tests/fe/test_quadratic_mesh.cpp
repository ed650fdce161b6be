// --order 2: every element edge gets exactly one shared mid-edge node at its midpoint, in
// ABAQUS's node order, and the written deck reads back with the same elements.
#include "support/mesh_files.h"
#include "support/temp_dir.h"

#include "vdbmesh/fe/fe_model.h"
#include "vdbmesh/fe/fe_sets.h"
#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/write/write_mesh.h"

#include <gtest/gtest.h>

#include <set>

namespace vdbmesh::test {
namespace {

VolumeMesh
sphereMesh(ElementMode mode)
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {16, 16, 16};
    p.spacing = {{1, 1, 1}};
    p.radius = 5.3;
    MeshParams params;
    params.iso = 500;
    params.mode = mode;
    return meshScan(denseToScan(makePhantom(p)), params);
}

// Expects node m to sit at the midpoint of a and b.
void
expectMidpoint(const VolumeMesh& mesh, std::uint32_t m, std::uint32_t a, std::uint32_t b)
{
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(mesh.nodes[3 * m + k], 0.5 * (mesh.nodes[3 * a + k] + mesh.nodes[3 * b + k]));
    }
}

class QuadraticMesh : public ::testing::TestWithParam<ElementMode>
{};

TEST_P(QuadraticMesh, OneSharedMidpointPerEdgeInAbaqusOrder)
{
    VolumeMesh mesh = sphereMesh(GetParam());
    const std::uint64_t linearNodes = mesh.nodeCount();
    // The distinct edges, counted independently of the implementation.
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    auto note = [&](std::uint32_t a, std::uint32_t b) {
        edges.insert({std::min(a, b), std::max(a, b)});
    };
    const int hexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4},
        {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    const int tetEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    const int pyramidEdges[8][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
    for (std::size_t e = 0; e < mesh.hexCount(); ++e)
        for (const auto& d : hexEdges) note(mesh.hexes[8 * e + d[0]], mesh.hexes[8 * e + d[1]]);
    for (std::size_t e = 0; e < mesh.tetCount(); ++e)
        for (const auto& d : tetEdges) note(mesh.tets[4 * e + d[0]], mesh.tets[4 * e + d[1]]);
    for (std::size_t e = 0; e < mesh.pyramidCount(); ++e)
        for (const auto& d : pyramidEdges)
            note(mesh.pyramids[5 * e + d[0]], mesh.pyramids[5 * e + d[1]]);

    elevateToQuadratic(mesh);
    EXPECT_EQ(mesh.nodeCount(), linearNodes + edges.size());
    std::set<std::uint32_t> used;
    for (std::size_t e = 0; e < mesh.hexCount(); ++e)
        for (int i = 0; i < 12; ++i) {
            const std::uint32_t m = mesh.hexMidEdges[12 * e + i];
            expectMidpoint(
                mesh, m, mesh.hexes[8 * e + hexEdges[i][0]], mesh.hexes[8 * e + hexEdges[i][1]]);
            used.insert(m);
        }
    for (std::size_t e = 0; e < mesh.tetCount(); ++e)
        for (int i = 0; i < 6; ++i) {
            const std::uint32_t m = mesh.tetMidEdges[6 * e + i];
            expectMidpoint(
                mesh, m, mesh.tets[4 * e + tetEdges[i][0]], mesh.tets[4 * e + tetEdges[i][1]]);
            used.insert(m);
        }
    for (std::size_t e = 0; e < mesh.pyramidCount(); ++e)
        for (int i = 0; i < 8; ++i) {
            const std::uint32_t m = mesh.pyramidMidEdges[8 * e + i];
            expectMidpoint(mesh, m, mesh.pyramids[5 * e + pyramidEdges[i][0]],
                mesh.pyramids[5 * e + pyramidEdges[i][1]]);
            used.insert(m);
        }
    // Shared: as many distinct mid-edge nodes in use as there are edges, all new.
    EXPECT_EQ(used.size(), edges.size());
    EXPECT_GE(*used.begin(), linearNodes);
}

TEST_P(QuadraticMesh, DeckReadsBackWithTheSurfaceMidNodes)
{
    VolumeMesh mesh = sphereMesh(GetParam());
    elevateToQuadratic(mesh);
    FeModel model;
    computeFeSets(mesh, FeSetsParams{}, model);
    TempDir dir;
    MeshFileOptions options;
    options.dialect = InpDialect::CALCULIX;
    options.model = &model;
    writeMesh(dir.file("q.inp"), mesh, options);
    const InpDeck deck = readInpDeck(dir.file("q.inp"));
    EXPECT_EQ(deck.nodeCount(), mesh.nodeCount());
    EXPECT_EQ(deck.elementCount(), mesh.elementCount());
    for (const auto& block : deck.elements)
        EXPECT_TRUE(block.type->nodes == 10 || block.type->nodes == 20) << block.type->name;
    // Each transition face's diagonal mid-node is tied to the hex face: three equations.
    MeshFileOptions plain;
    writeMesh(dir.file("plain.inp"), mesh, plain);
    const std::string text = readBytes(dir.file("plain.inp"));
    std::size_t equations = 0;
    for (auto at = text.find("*EQUATION\n9\n"); at != std::string::npos;
         at = text.find("*EQUATION\n9\n", at + 1))
        ++equations;
    EXPECT_EQ(equations, 3 * mesh.transitionFaces);
    if (GetParam() == ElementMode::HEX_TET) {
        EXPECT_GT(mesh.transitionFaces, 0u);
    }
    if (GetParam() == ElementMode::VOXEL) return;  // no edge nodes, no SURFACE set
    // A closed triangulated boundary has 3F/2 edges: one mid-node each, beside the edge nodes.
    const auto& surface = deck.nodeSets.at("SURFACE");
    if (GetParam() == ElementMode::HEX_TET || GetParam() == ElementMode::TET) {
        EXPECT_EQ(surface.size(), mesh.edgeNodes + 3 * model.boundaryFaces.size() / 2);
    }
    std::array<std::uint32_t, 4> corners;
    for (const auto& f : model.boundaryFaces) {
        const int n = faceCorners(mesh, f.element, f.face, corners);
        for (int i = 0; i < n; ++i) {
            const std::uint64_t id =
                std::uint64_t(midEdgeNode(mesh, corners[i], corners[(i + 1) % n])) + 1;
            ASSERT_TRUE(std::binary_search(surface.begin(), surface.end(), id));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, QuadraticMesh,
    ::testing::Values(
        ElementMode::HEX_TET, ElementMode::HEX_PYRAMID_TET, ElementMode::TET, ElementMode::VOXEL),
    [](const auto& info) {
        std::string n = elementModeName(info.param);
        for (char& c : n) c = c == '-' ? '_' : c;
        return n;
    });

}  // namespace
}  // namespace vdbmesh::test
