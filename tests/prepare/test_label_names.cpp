// The label-name table (label_names.h): the file format with comments, names as ABAQUS set
// names, labels given as numbers or names, and the errors that name the file and line.
#include "support/temp_dir.h"

#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(LabelNames, ReadsTheTableAndNamesTheBadLine)
{
    TempDir dir;
    std::ofstream(dir.file("names.txt")) << "# vertebrae\n22 L3\n\n23 L4  # lumbar\n-1 air\n";
    const auto names = readLabelNames(dir.file("names.txt"));
    EXPECT_EQ(names, (std::map<std::int32_t, std::string>{{22, "L3"}, {23, "L4"}, {-1, "air"}}));
    std::ofstream(dir.file("bad.txt")) << "22 L3\nL4 23\n";
    try {
        readLabelNames(dir.file("bad.txt"));
        FAIL() << "a line that is not NUMBER NAME was read";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("bad.txt") + ":2: expected \"NUMBER NAME\"");
    }
    EXPECT_EQ(abaqusSetName("L3"), "L3");
    const std::string set = abaqusSetName("3 body-left");
    ASSERT_FALSE(set.empty());
    EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(set[0]))) << set;
    for (char c : set) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_') << set;
}

TEST(LabelNames, LabelIsANumberOrAName)
{
    const std::map<std::int32_t, std::string> names{{22, "L3"}, {49, "body"}};
    EXPECT_EQ(parseLabel("22", names), 22);
    EXPECT_EQ(parseLabel("-5", names), -5);
    EXPECT_EQ(parseLabel("body", names), 49);
    EXPECT_THROW(parseLabel("L4", names), UsageError);
    // Fuzz findings: these escaped as std::invalid_argument / std::out_of_range (exit 1, an
    // "internal error"), and 4294967318 read as 22 after truncation to 32 bits.
    EXPECT_THROW(parseLabel("-", names), UsageError);
    EXPECT_THROW(parseLabel("99999999999999999999", names), UsageError);
    EXPECT_THROW(parseLabel("4294967318", names), UsageError);
}

}  // namespace
}  // namespace vdbmesh::test
