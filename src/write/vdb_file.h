/// @file vdb_file.h
/// @brief .vdb files written whole or not at all, and the same bytes for the same grids.
#pragma once

#include <openvdb/openvdb.h>

#include <string>

namespace vdbmesh::detail {

/// @brief Writes `grids` to `path` through a temporary (AtomicFile). OpenVDB stamps every file
/// with a random UUID; it is replaced by one derived from the file's other bytes, so that
/// the same grids give the same file, as every other output of vdbmesh does.
/// @throw OutputError naming the file when it cannot be written.
void writeVdbFile(const std::string& path, const openvdb::GridPtrVec& grids);

}  // namespace vdbmesh::detail
