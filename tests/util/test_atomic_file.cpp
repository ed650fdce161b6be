// AtomicFile (atomic_file.h): the target appears only at commit, whole; an uncommitted file
// leaves neither target nor temporary; requireWritable refuses a folder that does not exist.
#include "support/temp_dir.h"

#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, TargetAppearsAtCommitOnlyAndNothingIsLeftOtherwise)
{
    TempDir dir;
    const std::string target = dir.file("mesh.inp");
    {
        AtomicFile file(target);
        EXPECT_EQ(file.path(), target);
        // The temporary keeps the name as its suffix, in the target's folder.
        EXPECT_EQ(fs::path(file.temporaryPath()).parent_path(), fs::path(target).parent_path());
        EXPECT_NE(file.temporaryPath().find("mesh.inp"), std::string::npos);
        std::ofstream(file.temporaryPath()) << "*NODE\n";
        EXPECT_FALSE(fs::exists(target));
        file.commit();
        EXPECT_FALSE(fs::exists(file.temporaryPath()));
    }
    EXPECT_TRUE(fs::exists(target));
    std::string temporary;
    {
        AtomicFile file(dir.file("half.inp"));
        temporary = file.temporaryPath();
        std::ofstream(temporary) << "*NO";  // a writer that fails before commit
    }
    EXPECT_FALSE(fs::exists(dir.file("half.inp")));
    EXPECT_FALSE(fs::exists(temporary));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, RequireWritableRefusesAMissingFolderAndLeavesNothing)
{
    TempDir dir;
    EXPECT_NO_THROW(requireWritable(dir.file("ok.vtu")));
    EXPECT_FALSE(fs::exists(dir.file("ok.vtu")));
    EXPECT_THROW(requireWritable(dir.file("no/such/folder/m.vtu")), OutputError);
}

}  // namespace
}  // namespace vdbmesh::test
