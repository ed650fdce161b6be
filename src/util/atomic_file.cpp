#include "vdbmesh/util/atomic_file.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/interruption.h"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <stdexcept>
#include <unistd.h>

namespace vdbmesh {

AtomicFile::AtomicFile(std::string path) : mPath(std::move(path))
{
    const std::filesystem::path p(mPath);
    const std::string name =
        ".vdbmesh-partial-" + std::to_string(::getpid()) + "-" + p.filename().string();
    mTemporary = (p.parent_path() / name).string();
    mSlot = detail::registerTemporary(mTemporary.c_str());
}

AtomicFile::~AtomicFile()
{
    if (!mCommitted) std::remove(mTemporary.c_str());
    detail::unregisterTemporary(mSlot);
}

void
AtomicFile::commit()
{
    detail::unregisterTemporary(mSlot);  // from here the file is finished: an interruption keeps it
    mSlot = -1;
    if (std::rename(mTemporary.c_str(), mPath.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(mTemporary.c_str());
        throw OutputError(mPath + ": cannot move the finished file into place (" + reason + ")");
    }
    mCommitted = true;
}

void
requireWritable(const std::string& path)
{
    AtomicFile probe(path);
    std::FILE* f = std::fopen(probe.temporaryPath().c_str(), "wb");
    if (!f) throw OutputError(path + ": cannot write here (" + std::strerror(errno) + ")");
    std::fclose(f);
    // The destructor removes the probe.
}

}  // namespace vdbmesh
