// sha256File and sha256Text (file_hash.h): the standard test vectors, a folder hashed as its files in name
// order with their names, and the error for a missing file.
#include "support/temp_dir.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/file_hash.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(FileHash, KnownDigestsAndFolders)
{
    TempDir dir;
    std::ofstream(dir.file("abc"), std::ios::binary) << "abc";
    EXPECT_EQ(sha256File(dir.file("abc")),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    // A folder: each file as its name, a NUL and its bytes, in name order.
    std::filesystem::create_directory(dir.file("series"));
    std::ofstream(dir.file("series/b.dcm"), std::ios::binary) << "2";
    std::ofstream(dir.file("series/a.dcm"), std::ios::binary) << "1";
    std::ofstream(dir.file("joined"), std::ios::binary) << std::string("a.dcm\0"
                                                                       "1b.dcm\0"
                                                                       "2",
        14);
    EXPECT_EQ(sha256File(dir.file("series")), sha256File(dir.file("joined")));
    EXPECT_EQ(sha256Text("abc"), sha256File(dir.file("abc")));
    EXPECT_EQ(sha256Text(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_THROW(sha256File(dir.file("missing")), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
