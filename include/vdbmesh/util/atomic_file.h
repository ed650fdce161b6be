/// @file atomic_file.h
/// @brief Output that appears whole or not at all: write to a temporary name in the target's
/// folder, rename over the target when complete, remove the temporary otherwise.
#pragma once

#include <string>

namespace vdbmesh {

class AtomicFile
{
public:
    /// @brief Plans to write `path`; nothing is created yet. The temporary keeps the file's
    /// full name as its suffix, so writers that choose a format by extension still work.
    explicit AtomicFile(std::string path);
    /// Removes the temporary unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& temporaryPath() const { return mTemporary; }
    const std::string& path() const { return mPath; }

    /// @brief Renames the temporary over the target.
    /// @throw std::runtime_error naming the target when the rename fails.
    void commit();

private:
    std::string mPath;
    std::string mTemporary;
    bool mCommitted = false;
    int mSlot = -1;  // in the interruption handler's list of unfinished outputs
};

/// @brief Checks, before any work, that `path` can be created: makes and removes the file's
/// temporary. @throw OutputError naming the file and the reason.
void requireWritable(const std::string& path);

}  // namespace vdbmesh
