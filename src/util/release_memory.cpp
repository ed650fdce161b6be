#include "vdbmesh/util/release_memory.h"

#include <cstddef>
#include <malloc.h>

// jemalloc's control call, when the program is linked with jemalloc (the CLI is): weak, so that
// the library links without it.
extern "C" int mallctl(const char* name, void* oldValue, std::size_t* oldSize, void* newValue,
    std::size_t newSize) __attribute__((weak));

namespace vdbmesh {

void
releaseFreedMemory()
{
    if (&mallctl != nullptr) {
        mallctl("arena.4096.purge", nullptr, nullptr, nullptr, 0);  // 4096: MALLCTL_ARENAS_ALL
    } else {
        malloc_trim(0);
    }
}

}  // namespace vdbmesh
