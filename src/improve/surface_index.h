// The mesh's boundary triangles, bucketed by lattice cell, so that a warp (corner_warp.cpp)
// can check that the triangles it creates meet no other part of the surface. With every
// element positive, an embedded boundary surface is what rules out elements overlapping
// elsewhere (the mesh's covering number is the winding number of its boundary).
#pragma once

#include "vdbmesh/mesh/volume_mesh.h"
#include "vdbmesh/read/scan_geometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace vdbmesh::detail {

using SurfaceTriangle = std::array<std::uint32_t, 3>;

class SurfaceIndex
{
public:
    /// Indexes the boundary triangles of `mesh` (faces of one tet whose nodes are all edge nodes).
    SurfaceIndex(const VolumeMesh& mesh, const ScanGeometry& geometry);

    /// Registers a triangle created by a warp.
    void add(const SurfaceTriangle& t);

    /// A node taken to be at `to` rather than where the mesh has it.
    struct MovedNode
    {
        std::uint32_t node;
        std::array<double, 3> to;
    };

    /// What one thread's queries keep between them: per triangle, the last query that tested
    /// it (so that a triangle in several of a fan's cells is tested once).
    struct Marks
    {
        std::vector<std::uint32_t> seen;
        std::uint32_t query = 0;
    };

    /// Whether some triangle of `fan` meets a registered triangle, or another triangle of
    /// `fan`, anywhere but at the vertices and edges they share. Registered triangles for which
    /// `stale` is true (they hold a node that a warp removed or moved) are skipped. With
    /// `moved`, that node is taken to be where it says. Reads only the index: queries with
    /// marks of their own may run at the same time on several threads, as long as nothing is
    /// added or moved meanwhile.
    bool crosses(const std::vector<SurfaceTriangle>& fan,
        const std::function<bool(const SurfaceTriangle&)>& stale, Marks& marks,
        const MovedNode* moved = nullptr) const;

private:
    std::array<double, 3> position(std::uint32_t v) const;
    template<typename At, typename Fn>
    void forEachCell(const SurfaceTriangle& t, const At& at, Fn&& fn) const;

    const VolumeMesh& mMesh;
    ScanGeometry mGeometry;
    std::vector<SurfaceTriangle> mTriangles;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>
        mCells;  // lattice cell -> triangles
};

/// @brief The boundary triangles of a mesh whose boundary nodes each stay within `drift`
/// voxels of where they were when indexed, along every index axis (the relaxation's leash,
/// node_relax.cpp): each triangle is kept once, under the lowest lattice cell its box touched
/// then, and a query visits the cells a triangle within the drift could be kept under. No
/// triangle is ever added or moved, so the index is a sorted array (20 bytes a triangle)
/// rather than a map of cells.
class LeashedSurfaceIndex
{
public:
    LeashedSurfaceIndex(const VolumeMesh& mesh, const ScanGeometry& geometry, double drift);

    /// SurfaceIndex::crosses for this index: whether a triangle of `fan` meets another of `fan`
    /// or an indexed triangle for which `stale` is false, with `moved` where it says. Reads only
    /// the index: safe on several threads at once.
    bool crosses(const std::vector<SurfaceTriangle>& fan,
        const std::function<bool(const SurfaceTriangle&)>& stale,
        const SurfaceIndex::MovedNode* moved = nullptr) const;

private:
    const VolumeMesh& mMesh;
    ScanGeometry mGeometry;
    double mDrift;
    std::array<double, 3> mExtent{};       // the widest triangle along each index axis, indexed
    std::vector<std::uint64_t> mCellKeys;  // latticePointKey of each triangle's cell, ascending
    std::vector<SurfaceTriangle> mTriangles;
};

/// @brief Whether triangles `a` and `b` (node ids, positions from `at`) meet anywhere but at
/// the vertices they share. Conservative: touching counts as meeting. Triangles sharing two
/// vertices are taken as meeting only when they fold onto each other.
bool trianglesMeet(const SurfaceTriangle& a, const SurfaceTriangle& b,
    const std::function<std::array<double, 3>(std::uint32_t)>& at);

}  // namespace vdbmesh::detail
