#include "huge_pages.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

namespace vdbmesh::cli {

void
restartWithHugePages(char** argv)
{
    constexpr const char* kTunable = "glibc.malloc.hugetlb";
    if (std::getenv("VDBMESH_NO_HUGE_PAGES")) return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, kTunable)) return;   // set by us or by the user
    std::string value = tunables && *tunables ? std::string(tunables) + ":" : std::string();
    value += std::string(kTunable) + "=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Still here: the restart failed; run without.
}

}  // namespace vdbmesh::cli
