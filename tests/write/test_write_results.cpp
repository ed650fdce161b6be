// Solver results as .vtu (write_results.h): von Mises of known stress states, and a results
// file with the deck's element and a nodal field, read back.
#include "support/mesh_files.h"
#include "support/temp_dir.h"

#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/write/write_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(WriteResults, VonMisesOfUniaxialAndPureShear)
{
    const double uniaxial[6] = {-70, 0, 0, 0, 0, 0}, shear[6] = {0, 0, 0, 0, 0, 10};
    EXPECT_DOUBLE_EQ(vonMises(uniaxial), 70.0);
    EXPECT_DOUBLE_EQ(vonMises(shear), 10.0 * std::sqrt(3.0));
}

TEST(WriteResults, DeckMeshWithItsNodalField)
{
    TempDir dir;
    std::ofstream(dir.file("d.inp")) << "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n"
                                        "*ELEMENT, TYPE=C3D4, ELSET=E\n1, 1, 2, 3, 4\n";
    const InpDeck deck = readInpDeck(dir.file("d.inp"));
    FrdField u;
    u.name = "DISP";
    u.components = 3;
    u.componentNames = {"D1", "D2", "D3"};
    u.nodes = {1, 2, 3, 4};
    u.values = {0, 0, 0, 0.5, 0, 0, 0, 0.25, 0, 0, 0, -0.125};
    writeResultsVtu(dir.file("r.vtu"), deck, {{"DISP", u}});
    const ParsedMesh m = readVtu(dir.file("r.vtu"));
    ASSERT_EQ(m.mesh.elements.size(), 1u);
    EXPECT_EQ(m.mesh.nodes.size(), 4u);
    std::ifstream in(dir.file("r.vtu"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("Name=\"U\""), std::string::npos) << "no displacement field";
}

}  // namespace
}  // namespace vdbmesh::test
