// The .vtu reader of `vdbmesh quality` (vtu_mesh.h): what a broken file gets is an InputError
// that says what is wrong, never an escaped standard exception.
#include "support/temp_dir.h"

#include "vdbmesh/readback/vtu_mesh.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(VtuMesh, BadAppendedOffsetIsAnInputError)
{
    // Fuzz finding: a non-numeric offset escaped from std::stoull as std::invalid_argument.
    TempDir dir;
    for (const char* offset : {"x", "", "99999999999999999999999"}) {
        std::ofstream(dir.file("bad.vtu"))
            << "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece>"
               "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
               "offset=\""
            << offset
            << "\"/></Points></Piece></UnstructuredGrid><AppendedData "
               "encoding=\"raw\">_</AppendedData></VTKFile>";
        try {
            readVtuCorners(dir.file("bad.vtu"));
            ADD_FAILURE() << "offset '" << offset << "' was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bad offset"), std::string::npos) << e.what();
        }
    }
}

TEST(VtuMesh, IndexOutOfRangeIsAnInputError)
{
    // Fuzz finding: an ASCII connectivity value of 7.8e45 was converted to int64 (undefined).
    TempDir dir;
    std::ofstream(dir.file("big.vtu"))
        << "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece>"
           "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 "
           "0 0 0 1 0 0 0 1</DataArray></Points>"
           "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 "
           "7.8e45</DataArray>"
           "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells>"
           "</Piece></UnstructuredGrid></VTKFile>";
    try {
        readVtuCorners(dir.file("big.vtu"));
        FAIL() << "an index of 7.8e45 was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vdbmesh::test
