#include "huge_pages.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace vdbmesh::cli {

namespace {

// Whether the command names an input big enough for the restart (about 0.1 s: the libraries
// load twice) to pay: a file of 32 MB or more, or a folder (a DICOM series).
bool
namesLargeInput(int argc, char** argv)
{
    constexpr off_t kLargeInput = 32 << 20;
    for (int i = 2; i < argc; ++i) {
        struct stat st;
        if (stat(argv[i], &st) != 0) continue;
        if (S_ISDIR(st.st_mode) || (S_ISREG(st.st_mode) && st.st_size >= kLargeInput)) return true;
    }
    return false;
}

}  // namespace

void
restartWithHugePages(int argc, char** argv)
{
    constexpr const char* kTunable = "glibc.malloc.hugetlb";
    if (std::getenv("VDBMESH_NO_HUGE_PAGES")) return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, kTunable)) return;   // set by us or by the user
    if (!namesLargeInput(argc, argv)) return;
    std::string value = tunables && *tunables ? std::string(tunables) + ":" : std::string();
    value += std::string(kTunable) + "=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Still here: the restart failed; run without.
}

}  // namespace vdbmesh::cli
