// The slabs' scratch file (spill_file.h): what is written comes back at its span, nothing is
// left in the directory, and a directory that takes no file is an error naming it.
#include "util/spill_file.h"

#include "support/temp_dir.h"

#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>
#include <vector>

namespace vdbmesh::test {
namespace {

TEST(SpillFile, GivesBackWhatWasWrittenAndLeavesNoFile)
{
    TempDir dir;
    {
        detail::SpillFile spill(dir.path().string());
        std::vector<double> a(1000);
        std::iota(a.begin(), a.end(), 0.5);
        std::vector<std::uint32_t> b(333, 7);
        const auto atA = spill.write(a.data(), a.size());
        const auto empty = spill.write(b.data(), 0);
        const auto atB = spill.write(b.data(), b.size());
        EXPECT_EQ(spill.size(), a.size() * sizeof(double) + b.size() * sizeof(std::uint32_t));
        EXPECT_EQ(empty.bytes, 0u);
        std::vector<std::uint32_t> b2(b.size());
        std::vector<double> a2(a.size());
        spill.read(atB, b2.data());
        spill.read(atA, a2.data());
        spill.read(empty, nullptr);
        EXPECT_EQ(a2, a);
        EXPECT_EQ(b2, b);
        EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "unlinked as soon as it is made";
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(SpillFile, ADirectoryThatTakesNoFileIsAnErrorNamingIt)
{
    TempDir dir;
    const std::string missing = (dir.path() / "no" / "such").string();
    try {
        detail::SpillFile spill(missing);
        FAIL() << "made a file in a folder that does not exist";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vdbmesh::test
