// What an interruption leaves (interruption.h): in a child process with the handlers, SIGTERM
// removes the registered temporary, prints one line and exits with 128 + 15; an unregistered
// file stays.
#include "support/temp_dir.h"

#include "vdbmesh/util/interruption.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace vdbmesh::test {
namespace {

TEST(Interruption, SigtermRemovesRegisteredTemporariesAndExits143)
{
    TempDir dir;
    const std::string temporary = dir.file("mesh.inp.tmp"), kept = dir.file("kept.tmp");
    auto interruptedWrite = [&] {
        installInterruptionHandlers();
        std::ofstream(temporary) << "*NODE\n";
        std::ofstream(kept) << "*NODE\n";
        detail::registerTemporary(temporary.c_str());
        const int other = detail::registerTemporary(kept.c_str());
        detail::unregisterTemporary(other);
        std::raise(SIGTERM);
    };
    EXPECT_EXIT(interruptedWrite(), testing::ExitedWithCode(143),
        "vdbmesh: terminated \\(SIGTERM\\); unfinished output removed");
    EXPECT_FALSE(std::filesystem::exists(temporary));
    EXPECT_TRUE(std::filesystem::exists(kept));
}

}  // namespace
}  // namespace vdbmesh::test
