/// @file scan.h
/// @brief A scan as the mesher sees it: a sparse OpenVDB float grid in index space and the
/// geometry that maps its indices to world millimetres.
#pragma once

#include "vdbmesh/read/dense_image.h"
#include "vdbmesh/read/scan_geometry.h"

#include "vdbmesh/util/vdb_trees.h"

#include <array>

namespace vdbmesh {

struct Scan
{
    /// Voxel values at integer index points. Unstored voxels (and everything outside the scan)
    /// read as the background, which is the scan's smallest value.
    openvdb::FloatGrid::Ptr grid;
    ScanGeometry geometry;
    /// The index region the scan covers (inclusive): 0..dims-1 for an image file, the active
    /// bounding box for a .vdb grid. Cells outside it see only the background.
    openvdb::CoordBBox indexBox;
};

/// @brief The sparse grid of a dense image: values equal to the image's minimum (air, in CT)
/// become the background and are not stored; every other value is stored exactly. The grid's
/// transform is set from the geometry (affine, mirrored ones included).
Scan denseToScan(const DenseImage& image);

/// @brief Gives `grid` the transform of `geometry` (affine, mirrored ones included), the name
/// "ct" and the fog-volume class.
void setScanTransform(openvdb::FloatGrid& grid, const ScanGeometry& geometry);

}  // namespace vdbmesh
