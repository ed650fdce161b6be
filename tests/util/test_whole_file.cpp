// readWholeFile (whole_file.h): every byte of a binary file, the empty file, and the one-line
// errors that name the file.
#include "support/temp_dir.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/whole_file.h"

#include <gtest/gtest.h>

#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(WholeFile, ReadsEveryByteAndNamesTheFileItCannotOpen)
{
    TempDir dir;
    std::string bytes;
    for (int i = 0; i < 70000; ++i) bytes.push_back(char(i * 7 % 256));  // NULs included
    std::ofstream(dir.file("b.bin"), std::ios::binary) << bytes;
    EXPECT_EQ(readWholeFile(dir.file("b.bin")), bytes);
    std::ofstream(dir.file("empty"), std::ios::binary).flush();
    EXPECT_EQ(readWholeFile(dir.file("empty")), "");
    try {
        readWholeFile(dir.file("missing.nii"), "as a scan");
        FAIL() << "no error for a missing file";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("missing.nii") + ": cannot open as a scan");
    }
}

}  // namespace
}  // namespace vdbmesh::test
