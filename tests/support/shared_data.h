/// @file shared_data.h
/// @brief Where the real CT samples are: $VDBMESH_SHARED_DATA, else the data folder beside the
/// checkout. Tests that need them skip, saying why, when they are absent.
#pragma once

#include <filesystem>
#include <string>

namespace vdbmesh::test {

/// @brief The sample `relative` (e.g. "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz"), or "" when
/// it is not there.
inline std::string
sharedData(const std::string& relative)
{
    namespace fs = std::filesystem;
    const char* env = std::getenv("VDBMESH_SHARED_DATA");
    const fs::path root =
        env ? fs::path(env) : fs::path(VDBMESH_SOURCE_DIR) / ".." / "shared" / "data";
    const fs::path p = root / relative;
    std::error_code ec;
    return fs::exists(p, ec) ? p.string() : std::string();
}

}  // namespace vdbmesh::test

/// Skips the test with a message when a shared sample is missing.
#define VDBMESH_REQUIRE_SHARED(var, relative)                                                      \
    const std::string var = ::vdbmesh::test::sharedData(relative);                                 \
    if (var.empty())                                                                               \
    GTEST_SKIP()                                                                                   \
        << "shared sample " << (relative)                                                          \
        << " not found (set VDBMESH_SHARED_DATA or place ../shared/data beside the checkout)"
