// Reading what CalculiX writes (ccx_results.h): the .dat blocks of the last step and the .frd's
// fixed columns.
#include "support/temp_dir.h"

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <fstream>

namespace vdbmesh::test {
namespace {

void
writeSolverOutput(const std::string& path, const std::string& text)
{
    std::ofstream(path) << text;
}

TEST(CcxResults, ReadsTheDatBlocksOfTheLastStep)
{
    TempDir dir;
    writeSolverOutput(dir.file("r.dat"), R"(
 forces (fx,fy,fz) for set TOP and time  0.1000000E+01

         7  1.000000E+00 -2.000000E+00  3.000000E-01
         9 -4.000000E+00  5.000000E+00  6.000000E+00

 total force (fx,fy,fz) for set TOP and time  0.1000000E+01

       -3.000000E+00  3.000000E+00  6.300000E+00

 stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz) for set SURFACE_ELEMENTS and time  0.1000000E+01

        12   1  1.000000E+00  2.000000E+00  3.000000E+00  4.000000E+00  5.000000E+00  6.000000E+00
        12   2 -1.000000E+00 -2.000000E+00 -3.000000E+00 -4.000000E+00 -5.000000E+00 -6.000000E+00
)");
    const CcxDat dat = readCcxDat(dir.file("r.dat"));
    ASSERT_EQ(dat.forces.count("TOP"), 1u);
    EXPECT_EQ(
        dat.forces.at("TOP").nodes, (std::vector<std::uint64_t>{7, 9}));  // not the totals line
    EXPECT_DOUBLE_EQ(dat.forces.at("TOP").values[5], 6.0);
    const auto& s = dat.stresses.at("SURFACE_ELEMENTS");
    EXPECT_EQ(s.points, (std::vector<int>{1, 2}));
    EXPECT_DOUBLE_EQ(s.values[11], -6.0);
}

TEST(CcxResults, ReadsFrdFixedColumnsWithoutSeparators)
{
    TempDir dir;
    writeSolverOutput(dir.file("r.frd"),
        "    1C\n"
        "  100CL  101 1.000000000           2                     0    1           1\n"
        " -4  DISP        4    1\n"
        " -5  D1          1    2    1    0\n"
        " -5  D2          1    2    2    0\n"
        " -5  D3          1    2    3    0\n"
        " -5  ALL         1    2    0    0    1ALL\n"
        " -1         1-1.50000E+01 2.00000E-03-3.00000E+00\n"
        " -1        12 4.00000E+00-5.00000E+00 6.00000E+00\n"
        " -3\n 9999\n");
    const auto fields = readFrdNodalResults(dir.file("r.frd"));
    const FrdField& u = fields.at("DISP");
    EXPECT_EQ(u.components, 3);
    EXPECT_EQ(u.componentNames, (std::vector<std::string>{"D1", "D2", "D3"}));
    EXPECT_EQ(u.nodes, (std::vector<std::uint64_t>{1, 12}));
    EXPECT_EQ(u.values, (std::vector<double>{-15.0, 0.002, -3.0, 4.0, -5.0, 6.0}));
    writeSolverOutput(dir.file("b.frd"), "binary");
    EXPECT_THROW(readFrdNodalResults(dir.file("b.frd")), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
