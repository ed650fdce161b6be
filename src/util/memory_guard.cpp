#include "vdbmesh/util/memory_guard.h"

#include "vdbmesh/util/errors.h"

#include <fstream>
#include <sstream>
#include <sys/resource.h>

namespace vdbmesh {

std::size_t
availableMemoryBytes()
{
    std::size_t available = std::size_t(-1);
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::size_t kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit) {
        if (key == "MemAvailable:") {
            available = kib * 1024;
            break;
        }
    }
    struct rlimit limit
    {};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        available = std::min<std::size_t>(available, std::size_t(limit.rlim_cur));
    }
    return available;
}

void
requireMemoryFor(const std::string& what, std::size_t voxels)
{
    constexpr std::size_t kMaxVoxels = std::size_t(1) << 34;
    const std::size_t available = availableMemoryBytes();
    if (voxels > kMaxVoxels || voxels * kBytesPerScanVoxel > available) {
        std::ostringstream s;
        s << what << ": " << voxels << " voxels need about "
          << double(voxels) * kBytesPerScanVoxel / double(1 << 30) << " GiB, more than the "
          << double(available) / double(1 << 30)
          << " GiB available (is the header broken, or crop the scan)";
        throw InputError(s.str());
    }
}

}  // namespace vdbmesh
