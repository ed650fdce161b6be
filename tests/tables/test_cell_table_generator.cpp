// The cell-table generator (cell_table_generator.h) as a library: the same tables on every run,
// statistics that add up to the cases, and a rendered source whose header names the command
// that wrote it. (The proofs of the tables themselves: tests/mesher/test_cell_tables.cpp.)
#include "vdbmesh/tables/cell_table_generator.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace vdbmesh::test {
namespace {

TEST(CellTableGenerator, DeterministicWithStatisticsThatAddUp)
{
    for (CellTableMode mode : {CellTableMode::HEX_TET, CellTableMode::HEX_PYRAMID_TET}) {
        const GeneratedCellTable a = generateCellTable(mode), b = generateCellTable(mode);
        ASSERT_EQ(a.mode, mode);
        std::size_t tets = 0, pyramids = 0, most = 0, searched = 0, centred = 0;
        for (unsigned c = 0; c < 256; ++c) {
            const GeneratedCellCase& x = a.cases[c];
            EXPECT_EQ(x.tets, b.cases[c].tets) << c;
            EXPECT_EQ(x.pyramids, b.cases[c].pyramids) << c;
            EXPECT_EQ(x.surface, b.cases[c].surface) << c;
            EXPECT_EQ(x.method, b.cases[c].method) << c;
            tets += x.tets.size();
            pyramids += x.pyramids.size();
            most = std::max(most, x.tets.size() + x.pyramids.size());
            searched += x.method == CellCaseMethod::SEARCH;
            centred += x.method == CellCaseMethod::CENTRE_CONE;
        }
        EXPECT_EQ(a.totalTets, tets);
        EXPECT_EQ(a.totalPyramids, pyramids);
        EXPECT_EQ(a.maxElementsPerCase, most);
        EXPECT_EQ(a.searchedCases, searched);
        EXPECT_EQ(a.centreConedCases, centred);
        EXPECT_EQ(a.cases[0].method, CellCaseMethod::EMPTY);
        EXPECT_EQ(a.cases[255].method, CellCaseMethod::EMPTY);
        if (mode == CellTableMode::HEX_TET) {
            EXPECT_EQ(pyramids, 0u);
            EXPECT_EQ(centred, 0u);  // the centre node is the pyramid table's
        }
    }
}

TEST(CellTableGenerator, RenderedSourceNamesItsCommand)
{
    const auto hexTet = generateCellTable(CellTableMode::HEX_TET);
    const auto pyramid = generateCellTable(CellTableMode::HEX_PYRAMID_TET);
    const std::string a = renderCellTablesSource(hexTet, pyramid, "vdbmesh tables --write A.inc");
    const std::string b = renderCellTablesSource(hexTet, pyramid, "vdbmesh tables --write B.inc");
    EXPECT_NE(a.find("`vdbmesh tables --write A.inc`"), std::string::npos);
    // Only the header line differs.
    ASSERT_NE(a, b);
    EXPECT_EQ(a.substr(a.find('\n', a.find("A.inc"))), b.substr(b.find('\n', b.find("B.inc"))));
}

}  // namespace
}  // namespace vdbmesh::test
