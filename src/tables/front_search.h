/// @file front_search.h
/// @brief Steiner-free tetrahedralization of a small cell polyhedron by an advancing front
/// with backtracking, for the components no vertex can cone (docs/design.md §3 rule 4).
#pragma once

#include "tables/cell_boundary.h"

#include <optional>
#include <vector>

namespace vdbmesh::detail {

using Tet = std::array<int, 4>;

/// @brief Finds a tetrahedralization of the polyhedron bounded by `boundary` (outward
/// triangles over `vertices`) with the fewest tets up to `maxTets`.
///
/// Every tet is positive over the whole edge-parameter box (exact check) and the tets' faces
/// cancel pairwise except the boundary, which they cover once: with every tet positive, that
/// makes them tile the polyhedron for every parameter. Sampled-parameter separation tests only
/// prune the search. Deterministic: candidates are tried in ascending vertex order and the
/// work is bounded by a node budget, not by time.
std::optional<std::vector<Tet>> searchTetrahedralization(unsigned caseIndex,
    const std::vector<int>& vertices, const std::vector<Triangle>& boundary, int maxTets);

}  // namespace vdbmesh::detail
