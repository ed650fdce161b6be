/// @file mesh_invariants.h
/// @brief An independent checker of the mesh invariants of docs/design.md §6, for tests: element
/// orientation, face matching (conformity), transition faces, and a closed 2-manifold boundary.
#pragma once

#include "vdbmesh/util/vec3.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace vdbmesh::test {

enum class ElementKind { TET, PYRAMID, HEX };

/// @brief An element in vdbmesh's output node orders: tet det > 0; pyramid base (0-3)
/// counter-clockwise seen from apex 4; hex in ABAQUS C3D8 order.
struct CheckElement
{
    ElementKind kind = ElementKind::TET;
    std::array<int, 8> nodes{};
    int nodeCount() const
    {
        return kind == ElementKind::TET ? 4 : kind == ElementKind::PYRAMID ? 5 : 8;
    }
};

struct CheckMesh
{
    std::vector<Vec3> nodes;
    std::vector<CheckElement> elements;
    /// Nodes allowed on the boundary (edge nodes); all nodes when empty.
    std::vector<bool> surfaceNode;
};

struct InvariantReport
{
    std::size_t nonPositiveElements = 0;
    std::size_t unusedNodes = 0;
    std::size_t duplicateNodes = 0;
    std::size_t duplicateElements = 0;
    std::size_t overusedFaces = 0;    ///< faces in more than two elements or same-side pairs
    std::size_t cracks = 0;           ///< unmatched faces that are neither boundary nor transition
    std::size_t transitionFaces = 0;  ///< hex quads covered by two unmatched tet triangles
    std::size_t boundaryTriangles = 0;
    std::size_t nonManifoldEdges = 0;  ///< boundary edges not in exactly two opposite triangles
    std::size_t nonDiscVertices = 0;   ///< boundary vertices whose link is not one cycle
    std::size_t nonSurfaceBoundaryNodes = 0;
    std::size_t boundaryShells = 0;  ///< connected pieces of the boundary surface
    double minVolume = 0;
    double volume = 0;          ///< sum of element volumes
    double boundaryVolume = 0;  ///< volume enclosed by the boundary (divergence theorem)
    std::string firstProblem;

    /// True when every invariant of a conforming mesh (plus transition faces, if allowed) holds.
    bool ok() const
    {
        return nonPositiveElements == 0 && unusedNodes == 0 && duplicateNodes == 0 &&
            duplicateElements == 0 && overusedFaces == 0 && cracks == 0 && nonManifoldEdges == 0 &&
            nonDiscVertices == 0 && nonSurfaceBoundaryNodes == 0;
    }
};

/// @brief Checks `mesh`. Transition faces are allowed (counted) only when `allowTransitions`.
InvariantReport checkMeshInvariants(const CheckMesh& mesh, bool allowTransitions);

/// @brief Signed volume of tetrahedron (a, b, c, d).
double tetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace vdbmesh::test
