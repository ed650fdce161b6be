/// @file cube.h
/// @brief The one cube convention of vdbmesh: corner, edge and face numbering of a cell.
///
/// A *cell* is the cube whose lowest corner is voxel (i,j,k) in index space; its corners are
/// the voxel centres (i,j,k) + (x,y,z), x,y,z in {0,1}. Every table, case index and
/// connectivity array in vdbmesh uses the numbering drawn here. Output orders (ABAQUS C3D8,
/// VTK_HEXAHEDRON, ...) are mapped in the writers only.
///
/// @code
///            6 -------- e3 ------- 7            corner c = x + 2y + 4z
///           /|                    /|
///         e6 |                  e7 |            edges, lower corner -> upper corner:
///         /  e10               /   e11            x: e0 0-1  e1 2-3  e2 4-5  e3 6-7
///        4 -------- e2 ------- 5   |              y: e4 0-2  e5 1-3  e6 4-6  e7 5-7
///        |   |                 |   |              z: e8 0-4  e9 1-5  e10 2-6 e11 3-7
///        |   2 -------- e1 ----|-- 3            edge e has axis e / 4; the lower corner's
///       e8  /                 e9  /             voxel owns the edge (and its edge node)
///        | e4                  | e5
///        |/                    |/               faces f = 2*axis + side (side 1 = high):
///        0 -------- e0 ------- 1                  0: x=0  1: x=1  2: y=0  3: y=1  4: z=0  5: z=1
///
///   z                                           corners of a face are listed counter-
///   |  y                                        clockwise seen from outside the cube
///   | /                                         (right-hand normal points outward)
///   |/____ x
/// @endcode
///
/// Vertex ids inside a cell, as used by the element tables: 0-7 the corners, 8 + e the node on
/// edge e, and 20 the cell centre (a Steiner node used only in hex-pyramid-tet mode).
#pragma once

#include <array>
#include <cstdint>

namespace vdbmesh {

constexpr int kCubeCorners = 8;
constexpr int kCubeEdges = 12;
constexpr int kCubeFaces = 6;

/// First edge-node vertex id: edge e is vertex kEdgeVertexBase + e.
constexpr int kEdgeVertexBase = 8;
/// Vertex id of the cell centre (hex-pyramid-tet Steiner node).
constexpr int kCentreVertex = 20;
/// Number of distinct vertex ids a cell can use.
constexpr int kCellVertexCount = 21;

/// @brief Offset (x, y, z) of corner c from the cell's lowest corner: the bits of c.
constexpr std::array<int, 3>
cornerOffset(int c)
{
    return {c & 1, (c >> 1) & 1, (c >> 2) & 1};
}

/// @brief Corners of each edge, lower corner first; edge e runs along axis e / 4.
constexpr std::array<std::array<int, 2>, kCubeEdges> kEdgeCorners = {{
    {0, 1}, {2, 3}, {4, 5}, {6, 7},  // x
    {0, 2}, {1, 3}, {4, 6}, {5, 7},  // y
    {0, 4}, {1, 5}, {2, 6}, {3, 7},  // z
}};

/// @brief Axis (0 x, 1 y, 2 z) of edge e.
constexpr int
edgeAxis(int e)
{
    return e / 4;
}

/// @brief Corners of each face, counter-clockwise seen from outside; face f = 2 * axis + side.
constexpr std::array<std::array<int, 4>, kCubeFaces> kFaceCorners = {{
    {0, 4, 6, 2},  // x = 0
    {1, 3, 7, 5},  // x = 1
    {0, 1, 5, 4},  // y = 0
    {2, 6, 7, 3},  // y = 1
    {0, 2, 3, 1},  // z = 0
    {4, 5, 7, 6},  // z = 1
}};

/// @brief The Kuhn (Freudenthal) split of a full cell into six positive tetrahedra around the
/// diagonal from corner 0 to corner 7 (tet mode). Each face is cut on the diagonal from its
/// lowest to its highest corner, the diagonal rule 2 of docs/design.md §3 gives full faces of cut
/// cells, so the split conforms with the cut-cell tables.
constexpr std::array<std::array<int, 4>, 6> kKuhnTets = {{
    {0, 1, 3, 7},
    {0, 5, 1, 7},
    {0, 3, 2, 7},
    {0, 2, 6, 7},
    {0, 4, 5, 7},
    {0, 6, 4, 7},
}};

/// @brief Cell corners in ABAQUS C3D8 (and VTK_HEXAHEDRON) node order: the z = 0 face
/// counter-clockwise seen from z = 1, then the z = 1 face.
constexpr std::array<int, 8> kHexNodeOrder = {0, 1, 3, 2, 4, 5, 7, 6};

/// @brief The edge joining corners a and b, or -1 when they are not joined by a cube edge.
constexpr int
edgeBetween(int a, int b)
{
    for (int e = 0; e < kCubeEdges; ++e) {
        if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
            (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a)) {
            return e;
        }
    }
    return -1;
}

/// @brief True when corner c is inside in case `caseIndex` (bit c set).
constexpr bool
cornerInside(unsigned caseIndex, int c)
{
    return ((caseIndex >> c) & 1u) != 0;
}

/// @brief True when edge e of a cell in case `caseIndex` carries an edge node.
constexpr bool
edgeCrosses(unsigned caseIndex, int e)
{
    return cornerInside(caseIndex, kEdgeCorners[e][0]) !=
        cornerInside(caseIndex, kEdgeCorners[e][1]);
}

}  // namespace vdbmesh
