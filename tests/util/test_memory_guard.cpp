// The scan's memory guard (memory_guard.h): what a header claims is refused before anything is
// allocated, past the memory available or past 2^34 voxels, naming the file.
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/memory_guard.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

TEST(MemoryGuard, RefusesWhatCannotFitNamingTheFile)
{
    const std::size_t available = availableMemoryBytes();
    ASSERT_GT(available, std::size_t(1) << 20);  // this machine has some memory free
    EXPECT_NO_THROW(requireMemoryFor("small.nii", 512 * 512 * 100));
    const std::size_t tooMany = available / kBytesPerScanVoxel + 1;
    try {
        requireMemoryFor("huge.nii", tooMany);
        FAIL() << "not refused";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("huge.nii: ", 0), 0u) << e.what();
    }
    EXPECT_THROW(requireMemoryFor("broken.nii", (std::size_t(1) << 34) + 1), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
