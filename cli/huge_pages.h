// Transparent huge pages for the process's big buffers.
#pragma once

namespace vdbmesh::cli {

/// @brief Restarts the program once with glibc's malloc told to back its large allocations by
/// transparent huge pages (the tunable glibc.malloc.hugetlb=1, read only at process start).
///
/// Why: a mesh run allocates and first touches gigabytes in a few big arrays (image, grids,
/// mesh, face keys). With 4 KiB pages that is one page fault per 4 KiB, and on virtual
/// machines a fault is expensive: measured on the 256^3 vertebra, a third of the run's time
/// was the kernel clearing pages and handling faults; with huge pages the run took half the
/// time, byte-identical output. Kernels whose THP mode is "madvise" (Debian's default) need
/// the advice malloc then gives. Only when an argument names a file of 32 MB or more
/// (uncompressed, for .gz) or a folder: a restart loads the libraries twice (about 0.1 s),
/// which small inputs do not win back. Does nothing when the tunable is already set, when
/// VDBMESH_NO_HUGE_PAGES is set, or when the restart fails (the run goes on as it is).
void restartWithHugePages(int argc, char** argv);

}  // namespace vdbmesh::cli
