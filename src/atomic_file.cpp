#include "vdbmesh/atomic_file.h"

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
    const std::string name = ".vdbmesh-partial-" + std::to_string(::getpid()) + "-" +
                             p.filename().string();
    mTemporary = (p.parent_path() / name).string();
}

AtomicFile::~AtomicFile()
{
    if (!mCommitted) std::remove(mTemporary.c_str());
}

void
AtomicFile::commit()
{
    if (std::rename(mTemporary.c_str(), mPath.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(mTemporary.c_str());
        throw std::runtime_error(mPath + ": cannot move the finished file into place (" + reason + ")");
    }
    mCommitted = true;
}

}  // namespace vdbmesh
