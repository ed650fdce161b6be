// The CLI's memory allocator, and what the report says of it.
#pragma once

#include <string>

namespace vdbmesh::cli {

/// @brief The allocator the program runs on, for the report's provenance: "jemalloc VERSION,
/// thp MODE" (the normal build, cli/allocator.cpp) or "glibc malloc" (sanitizer builds, or a
/// build configured with -DVDBMESH_JEMALLOC=OFF).
std::string allocatorDescription();

}  // namespace vdbmesh::cli
