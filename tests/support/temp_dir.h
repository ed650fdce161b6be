/// @file temp_dir.h
/// @brief A fresh temporary folder per test, removed afterwards.
#pragma once

#include <filesystem>
#include <string>

namespace vdbmesh::test {

class TempDir
{
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (mPath / name).string(); }
    const std::filesystem::path& path() const { return mPath; }

private:
    std::filesystem::path mPath;
};

}  // namespace vdbmesh::test
