/// @file exact_cell_geometry.h
/// @brief Positions of a cell's vertices for a given case and edge parameters, in exact
/// integers (for proofs over the whole parameter box) and in doubles (for sampling).
///
/// Exact coordinates are scaled by kExactScale so that the box corners t = tau and t = 1 - tau
/// of every edge parameter (tau = 1/kExactScale = kEdgeTau) are integers. A tetrahedron's
/// signed volume is multilinear in the parameters of its (at most four) edge nodes, so a sign
/// that holds at every corner of the box holds on the whole box.
#pragma once

#include "vdbmesh/util/vec3.h"

#include <array>
#include <cstdint>

namespace vdbmesh::detail {

/// Exact coordinates are multiples of 1 / kExactScale of a voxel; tau is 1 / kExactScale.
constexpr std::int64_t kExactScale = 1000;

using ExactPoint = std::array<std::int64_t, 3>;

/// @brief Exact position of cell vertex v (0-20, see cube.h) in case `caseIndex` when each
/// edge e's parameter is tau (bit e of `farBits` clear) or 1 - tau (bit set), measured from the
/// edge's inside corner.
ExactPoint exactVertexPosition(unsigned caseIndex, int v, unsigned farBits);

/// @brief Position of cell vertex v in unit-cell coordinates for edge parameters t[e]
/// (measured from the inside corner of edge e).
Vec3 vertexPosition(unsigned caseIndex, int v, const double* t);

/// @brief Six times the signed volume of (a, b, c, d): det(b - a, c - a, d - a).
std::int64_t orient3dExact(
    const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d);
double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// @brief True when tetrahedron (v0, v1, v2, v3) has positive volume for every edge parameter
/// in [tau, 1 - tau]: checked exactly at every corner of the box of its edge nodes.
bool tetPositiveOverBox(unsigned caseIndex, const std::array<int, 4>& v);

/// @brief True when pyramid (b0, b1, b2, b3, apex), base normal (right-hand rule) towards the
/// apex, is positive for every parameter: both diagonal splits of its base give positive tets.
bool pyramidPositiveOverBox(unsigned caseIndex, const std::array<int, 5>& v);

/// @brief Bit mask of the cube faces (cube.h numbering) vertex v lies on: three for a
/// corner, two for an edge node, none for the centre.
unsigned vertexFaceMask(int v);

}  // namespace vdbmesh::detail
