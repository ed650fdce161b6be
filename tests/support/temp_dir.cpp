#include "support/temp_dir.h"

#include <atomic>
#include <unistd.h>

namespace vdbmesh::test {

TempDir::TempDir()
{
    static std::atomic<int> counter{0};
    mPath = std::filesystem::temp_directory_path() /
        ("vdbmesh-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(mPath);
    std::filesystem::create_directories(mPath);
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(mPath, ec);
}

}  // namespace vdbmesh::test
