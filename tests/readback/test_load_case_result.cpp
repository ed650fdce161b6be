// The load case's result (load_case_result.h): the reaction along the axis and the moment about
// it on the loaded end, the stiffness they give, and the errors for a deck without a load or a
// printout without its set.
#include "vdbmesh/readback/load_case_result.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

InpDeck
twoNodeDeck(const std::string& loadCase, double value)
{
    InpDeck deck;
    deck.nodeIds = {7, 9};
    deck.nodes = {1, 0, 5, -1, 0, 5};
    deck.nodeIndex = {{7, 0}, {9, 1}};
    deck.load.loadCase = loadCase;
    deck.load.reactionSet = "TOP";
    deck.load.axis = {0, 0, 1};
    deck.load.centre = {0, 0, 0};
    deck.load.value = value;
    return deck;
}

TEST(LoadCaseResult, ForceTorqueAndStiffnessAboutTheAxis)
{
    CcxDat dat;
    dat.forces["TOP"].nodes = {7, 9};
    dat.forces["TOP"].values = {0, 2, 50, 0, -2, 70};
    const LoadCaseResult c = loadCaseResult(twoNodeDeck("compression", -0.1), dat, "r.dat");
    EXPECT_EQ(c.nodes, 2u);
    EXPECT_DOUBLE_EQ(c.force, 120.0);
    EXPECT_DOUBLE_EQ(c.torque, 4.0);        // (1,0,0) x (0,2,0) + (-1,0,0) x (0,-2,0), about z
    EXPECT_DOUBLE_EQ(c.stiffness, 1200.0);  // -force / displacement: N/mm
    const LoadCaseResult t = loadCaseResult(twoNodeDeck("torsion", 0.01), dat, "r.dat");
    EXPECT_DOUBLE_EQ(t.stiffness, 400.0);  // torque / angle: N mm/rad
    // CalculiX's rigid bodies: the rotational node's "forces" are the moments.
    InpDeck rigid = twoNodeDeck("torsion", 0.01);
    rigid.load.momentSet = "ROT";
    dat.forces["ROT"].nodes = {9};
    dat.forces["ROT"].values = {0, 0, 6};
    EXPECT_DOUBLE_EQ(loadCaseResult(rigid, dat, "r.dat").torque, 10.0);
}

TEST(LoadCaseResult, RefusesWhatCannotBeSummed)
{
    CcxDat dat;
    dat.forces["TOP"].nodes = {7, 8};
    dat.forces["TOP"].values = {0, 0, 1, 0, 0, 1};
    EXPECT_THROW(loadCaseResult(twoNodeDeck("", 0), dat, "r.dat"), InputError);  // no load line
    // Issue 26, item 5: a deck without its magnitude, and a solve that carried nothing, used to
    // give a stiffness of 0 and exit 0.
    try {
        loadCaseResult(twoNodeDeck("compression", 0), dat, "r.dat");
        FAIL() << "a zero displacement was summed";
    } catch (const InputError& e) {
        EXPECT_EQ(
            std::string(e.what()), "r.dat: its deck's displacement is 0, which carries no load");
    }
    CcxDat nothing;
    nothing.forces["TOP"].nodes = {7, 9};
    nothing.forces["TOP"].values = {0, 0, 0, 0, 0, 0};
    EXPECT_THROW(loadCaseResult(twoNodeDeck("compression", -0.1), nothing, "r.dat"), InputError);
    EXPECT_THROW(loadCaseResult(twoNodeDeck("torsion", 0.01), nothing, "r.dat"), InputError);
    EXPECT_THROW(loadCaseResult(twoNodeDeck("compression", -0.1), CcxDat{}, "r.dat"), InputError);
    try {
        loadCaseResult(twoNodeDeck("compression", -0.1), dat, "r.dat");
        FAIL() << "a node the deck does not have was summed";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "r.dat: node 8 is not in the deck");
    }
}

}  // namespace
}  // namespace vdbmesh::test
