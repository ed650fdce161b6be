// The slab-major leaf order (docs/design.md §4): ids follow the leaves by z, then y, then x of
// their origin rather than OpenVDB's tree order, so that any split of the grid along z into
// slabs of whole leaf layers owns one contiguous range of each id kind, and the one-process
// order is the one-slab case of the same rule.
#pragma once

#include "vdbmesh/util/vdb_trees.h"

#include <cstddef>
#include <vector>

namespace vdbmesh::detail {

/// @brief Indices into `origins` (each a leaf's origin, in tree order) in slab-major order.
std::vector<std::size_t> slabMajorOrder(const std::vector<openvdb::Coord>& origins);

/// @brief The origin of every leaf of a LeafManager, in its order.
template<typename LeafManagerT>
std::vector<openvdb::Coord>
leafOrigins(const LeafManagerT& leaves)
{
    std::vector<openvdb::Coord> origins(leaves.leafCount());
    for (std::size_t i = 0; i < origins.size(); ++i) origins[i] = leaves.leaf(i).origin();
    return origins;
}

}  // namespace vdbmesh::detail
