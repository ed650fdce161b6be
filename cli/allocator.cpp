// Why jemalloc, and why huge pages: a mesh run allocates and first touches hundreds of MB in a
// few big arrays (grids, mesh, face keys). With 4 KiB pages that is a page fault per 4 KiB, and
// on virtual machines a fault is expensive. Debian's kernels give transparent huge pages only
// to memory advised with MADV_HUGEPAGE, and glibc's malloc advises only when the tunable
// glibc.malloc.hugetlb=1 is set at process start, which once meant restarting the program
// with it (the libraries loaded twice, 0.1-0.15 s a run). jemalloc takes its options from this
// variable, compiled in, so the advice costs nothing; it also reuses freed memory instead of
// returning it to the kernel at once, which saves clearing fresh pages. docs/benchmarks.md
// (session 11) has the figures. MALLOC_CONF=thp:default in the environment runs without.
#include "allocator.h"

#ifdef VDBMESH_WITH_JEMALLOC
#include <jemalloc/jemalloc.h>

const char* malloc_conf = "thp:always,metadata_thp:always";
#endif

namespace vdbmesh::cli {

std::string
allocatorDescription()
{
#ifdef VDBMESH_WITH_JEMALLOC
    const char* version = "?";
    const char* thp = "?";
    std::size_t size = sizeof version;
    mallctl("version", &version, &size, nullptr, 0);
    size = sizeof thp;
    mallctl("opt.thp", &thp, &size, nullptr, 0);
    return std::string("jemalloc ") + version + ", thp " + thp;
#else
    return "glibc malloc";
#endif
}

}  // namespace vdbmesh::cli
