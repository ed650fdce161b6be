/// @file classification_grids.h
/// @brief The grids behind a mesh, as a .vdb to inspect in Houdini, Blender or vdb_view when a
/// mesh looks wrong: which corners are inside and how every cell was classified.
#pragma once

#include "vdbmesh/read/scan.h"

#include "vdbmesh/util/vdb_trees.h"

#include <string>

namespace vdbmesh {

/// @brief Three grids in the scan's index space and transform:
/// - "scan" (float): the field that was meshed;
/// - "inside" (bool): the corners with value >= iso, active;
/// - "cell_case" (float, exact small integers): at each cell's lowest corner, its
///   marching-cubes case 1..255 (bit k: corner k at offset (k & 1, k >> 1 & 1, k >> 2 & 1)
///   inside): 255 is a full cell (a hex), anything else a cut cell; cells with no inside
///   corner are inactive. Float, not int, because most viewers render only float grids.
openvdb::GridPtrVec classificationGrids(const Scan& scan, double iso);

/// @brief Writes classificationGrids() to `path` (complete or not at all).
/// @throw OutputError naming the file.
void writeClassificationGrids(const std::string& path, const Scan& scan, double iso);

}  // namespace vdbmesh
