#include "huge_pages.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace vdbmesh::cli {

namespace {

constexpr std::uint64_t kLargeInput = 32 << 20;

// A gzip file's last four bytes hold its uncompressed size modulo 2^32 (RFC 1952, ISIZE).
std::uint64_t
gzipUncompressedSize(const char* path)
{
    std::uint64_t size = 0;
    if (FILE* f = std::fopen(path, "rb")) {
        unsigned char tail[4];
        if (std::fseek(f, -4, SEEK_END) == 0 && std::fread(tail, 1, 4, f) == 4) {
            size = tail[0] | (tail[1] << 8) | (tail[2] << 16) | (std::uint64_t(tail[3]) << 24);
        }
        std::fclose(f);
    }
    return size;
}

// Whether the command names an input big enough for the restart (about 0.1 s: the libraries
// load twice) to pay: a file of 32 MB or more (uncompressed, for .gz), or a folder (a DICOM
// series).
bool
namesLargeInput(int argc, char** argv)
{
    for (int i = 2; i < argc; ++i) {
        struct stat st;
        if (stat(argv[i], &st) != 0) continue;
        if (S_ISDIR(st.st_mode)) return true;
        if (!S_ISREG(st.st_mode)) continue;
        if (std::uint64_t(st.st_size) >= kLargeInput) return true;
        const std::size_t n = std::strlen(argv[i]);
        if (n > 3 && std::strcmp(argv[i] + n - 3, ".gz") == 0 && gzipUncompressedSize(argv[i]) >= kLargeInput) return true;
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
