/// @file cell_boundary.h
/// @brief The boundary of the inside part of one cell, derived from docs/design.md §3 rules 1-3:
/// face polygons, their fan triangulation, surface loops and inside components.
#pragma once

#include <array>
#include <vector>

namespace vdbmesh::detail {

using Triangle = std::array<int, 3>;
using Quad = std::array<int, 4>;

/// @brief Boundary pieces of a cell's inside region, every one oriented outward.
struct CellBoundary
{
    unsigned caseIndex = 0;
    /// Per face: the inside polygon (corners and edge nodes, counter-clockwise seen from
    /// outside), empty where the face has no inside corner. Ambiguous faces are joined.
    std::array<std::vector<int>, 6> facePolygons;
    /// Per face: true when all four corners are inside (a "full" face).
    std::array<bool, 6> fullFace{};
    /// Per face: the fan triangulation of rule 2 (from the smallest vertex in the
    /// translation-invariant order).
    std::array<std::vector<Triangle>, 6> faceTriangles;
    /// Surface loops (marching-cubes polygons), oriented so that a fan of a loop is outward.
    std::vector<std::vector<int>> loops;
    /// Inside component of each corner (-1 outside), of each face polygon and of each loop.
    std::array<int, 8> cornerComponent{};
    std::array<int, 6> faceComponent{};
    std::vector<int> loopComponent;
    int componentCount = 0;
};

/// @brief Derives the boundary of case `caseIndex` (1-254) from the cube descriptor.
CellBoundary buildCellBoundary(unsigned caseIndex);

/// @brief Index in `polygon` of its smallest vertex in the translation-invariant order of
/// rule 2: corners before edge nodes, then by position (z, then y, then x; edge nodes by their
/// edge's midpoint).
int fanStartIndex(const std::vector<int>& polygon);

/// @brief Fan triangulation of a polygon from polygon[start]; keeps the polygon's orientation.
std::vector<Triangle> fanTriangles(const std::vector<int>& polygon, int start);

}  // namespace vdbmesh::detail
