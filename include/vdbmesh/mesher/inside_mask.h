/// @file inside_mask.h
/// @brief Stage 1 of the mesher: which voxels are inside.
#pragma once

#include "vdbmesh/util/vdb_trees.h"

namespace vdbmesh {

/// @brief The voxels with value >= iso, by value (the active state is ignored: an inactive
/// voxel of 900 HU is bone). Inside tiles are voxelized, clipped to `scanBox` (inclusive, index
/// space) so that a huge tile in a .vdb file cannot make memory explode beyond the scan.
/// TBB-parallel over the grid's leaves; deterministic.
openvdb::MaskTree::Ptr buildInsideMask(
    const openvdb::FloatTree& tree, double iso, const openvdb::CoordBBox& scanBox);

/// @brief The cells (by their lowest corner) that may have an inside corner: `inside`
/// dilated by one in all 26 directions. A superset: the extra cells classify as empty.
openvdb::MaskTree::Ptr buildCellMask(const openvdb::MaskTree& inside);

}  // namespace vdbmesh
