// Stages and progress (pipeline_stage.h): every stage has its own name, start() reports the
// stage before it checks the flag, and a raised flag ends the call with CancelledError.
#include "vdbmesh/pipeline/pipeline_stage.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace vdbmesh::test {
namespace {

TEST(PipelineStage, NamesAreUniqueAndStartReportsThenChecks)
{
    std::set<std::string> names;
    for (int s = 0; s <= int(Stage::WRITE); ++s) names.insert(stageName(Stage(s)));
    EXPECT_EQ(names.size(), std::size_t(Stage::WRITE) + 1);
    EXPECT_STREQ(stageName(Stage::INSIDE_MASK), "inside mask");

    std::vector<Stage> seen;
    std::atomic<bool> cancel{false};
    Progress progress;
    progress.onStage = [&](Stage s) { seen.push_back(s); };
    progress.cancel = &cancel;
    EXPECT_NO_THROW(progress.start(Stage::READ));
    cancel = true;
    EXPECT_TRUE(progress.cancelled());
    EXPECT_THROW(progress.start(Stage::WRITE), CancelledError);
    EXPECT_EQ(seen, (std::vector<Stage>{Stage::READ, Stage::WRITE}));
    EXPECT_FALSE(Progress{}.cancelled());  // no flag: never cancelled
    EXPECT_NO_THROW(Progress{}.start(Stage::READ));
}

}  // namespace
}  // namespace vdbmesh::test
