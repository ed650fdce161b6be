// Reading decks (inp_deck.h): continuation lines, GENERATE, set names, the load line, errors that
// name the file and line; and fe-run's failures on a deck that is wrong.
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/write_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace vdbmesh::test {
namespace {

void
writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path) << text;
}

const char* kDeck = R"(*HEADING
a two-element deck
*NODE, NSET=NALL
1, 0., 0., 0.
2, 1., 0., 0.
3, 0., 1., 0.
4, 0., 0., 1.
5, 1.0e0, 1., 1.
*ELEMENT, TYPE=C3D4, ELSET=TETS
10, 1, 2, 3, 4
11, 2, 3, 4,
5
*NSET, NSET=BOTTOM, GENERATE
1, 3, 1
*NSET, NSET=BOTH
BOTTOM, 5
*ELSET, ELSET=ALL
TETS
** vdbmesh load: case=torsion set=BOTH axis=0,0,1 centre=0.5,0.5,0 angle=0.01
*STEP
*END STEP
)";

TEST(InpDeck, ReadsContinuationLinesGenerateAndSetNames)
{
    TempDir dir;
    writeText(dir.file("d.inp"), kDeck);
    const InpDeck deck = readInpDeck(dir.file("d.inp"));
    ASSERT_EQ(deck.nodeCount(), 5u);
    ASSERT_EQ(deck.elements.size(), 1u);
    EXPECT_EQ(deck.elements[0].ids, (std::vector<std::uint64_t>{10, 11}));
    EXPECT_EQ(deck.elements[0].connectivity, (std::vector<std::uint32_t>{0, 1, 2, 3, 1, 2, 3, 4}));
    EXPECT_EQ(deck.nodeSets.at("BOTH"), (std::vector<std::uint64_t>{1, 2, 3, 5}));
    EXPECT_EQ(deck.elementSets.at("ALL"), (std::vector<std::uint64_t>{10, 11}));
    EXPECT_EQ(deck.load.loadCase, "torsion");
    EXPECT_EQ(deck.load.reactionSet, "BOTH");
    EXPECT_DOUBLE_EQ(deck.load.centre[0], 0.5);
    EXPECT_DOUBLE_EQ(deck.load.value, 0.01);
    EXPECT_EQ(deck.heading, (std::vector<std::string>{"a two-element deck"}));
}

TEST(InpDeck, ErrorsNameTheFileAndLine)
{
    TempDir dir;
    const std::string path = dir.file("bad.inp");
    writeText(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n");
    try {
        readInpDeck(path);
        FAIL() << "an element on undefined nodes was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ":4: element 1 names undefined node 2"),
            std::string::npos)
            << e.what();
    }
    writeText(path, "*NODE\n1, 0, x, 0\n");
    EXPECT_THROW(readInpDeck(path), InputError);
    writeText(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=S4R\n");
    EXPECT_THROW(readInpDeck(path), InputError);
    EXPECT_THROW(readInpDeck(dir.file("missing.inp")), InputError);
    // Fuzz findings: set lines that expand without bound (a GENERATE range of 10^12 ids; a set
    // doubled by naming itself twice per line; a range whose step wraps past 2^64) are refused
    // by one limit on the members of all sets, not allocated.
    writeText(path, "*NODE\n1, 0, 0, 0\n*NSET, NSET=A, GENERATE\n1, 1000000000000, 1\n");
    EXPECT_THROW(readInpDeck(path), InputError);
    std::string doubling = "*NODE\n1, 0, 0, 0\n*NSET, NSET=A\n1\n";
    for (char c = 'B'; c <= 'Z'; ++c)
        doubling +=
            std::string("*NSET, NSET=") + c + "\n" + char(c - 1) + ", " + char(c - 1) + "\n";
    writeText(path, doubling);
    try {
        readInpDeck(path);
        FAIL() << "a set of 2^25 members from a few bytes was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ids in all"), std::string::npos) << e.what();
    }
    writeText(path,
        "*NODE\n1, 0, 0, 0\n*NSET, NSET=A, GENERATE\n18446744073709551614, 18446744073709551615, "
        "2\n");
    EXPECT_EQ(
        readInpDeck(path).nodeSets.at("A"), (std::vector<std::uint64_t>{18446744073709551614u}));
}

TEST(FeRun, FailsWithOneLineAndNoResults)
{
    TempDir dir;
    const std::string cli = cliPath();
    writeText(dir.file("plain.inp"), "*NODE\n1, 0, 0, 0\n");
    auto r = runCommand(cli + " fe-run plain.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("plain.inp: no \"** vdbmesh load:\" line"), std::string::npos) << r.err;
    // A deck ccx rejects (no material for its elements).
    writeText(dir.file("broken.inp"),
        std::string(kDeck).replace(
            std::string(kDeck).find("*STEP"), 5, "*BOUNDARY\nBOTTOM, 1, 3\n*STEP\n*STATIC"));
    r = runCommand(cli + " fe-run broken.inp --ccx /nonexistent/ccx", dir.path().string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/nonexistent/ccx: not found"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("broken_results.vtu")));
    if (!haveCcx()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed";
    r = runCommand(cli + " fe-run broken.inp", dir.path().string());
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("broken.inp: ccx failed"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("broken_results.vtu")));
}

}  // namespace
}  // namespace vdbmesh::test
