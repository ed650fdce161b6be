// The mesher's kernels (docs/design.md §4), each a function a test can call, and time, alone:
// after the cell mask (inside_mask.h), classifyCells counts what each leaf owns, idRanges gives
// each leaf its id ranges, allocateMesh sizes the mesh, numberNodes numbers and places the
// nodes, emitElements writes the elements into their slots. meshCells runs them in that order;
// meshScan (mesh_scan.h) is meshCells without the test hook.
#pragma once

#include "mesher/leaf_halo.h"

#include "vdbmesh/mesher/cell_tables.h"
#include "vdbmesh/mesher/mesh_scan.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace vdbmesh::detail {

/// What a cell of each case contributes, looked up once per mesh.
struct CaseInfo
{
    CellCaseElements entry;
    bool centre = false;  ///< its elements use the cell-centre node
};
using CaseInfos = std::array<CaseInfo, 256>;

CaseInfos caseInfos(ElementMode mode);

/// What one leaf of the cell mask owns: a corner node per inside voxel, an edge node per
/// crossing +x/+y/+z edge of a voxel, the centre nodes and the elements of its cells, and the
/// transition faces toward its cells' upper neighbours.
struct LeafCounts
{
    std::uint64_t corners = 0, edges = 0, centres = 0;
    std::uint64_t hexes = 0, tets = 0, pyramids = 0, transitions = 0;

    LeafCounts& operator+=(const LeafCounts& o)
    {
        corners += o.corners;
        edges += o.edges;
        centres += o.centres;
        hexes += o.hexes;
        tets += o.tets;
        pyramids += o.pyramids;
        transitions += o.transitions;
        return *this;
    }
};

/// @brief Classifies every cell of every leaf and counts what each leaf owns (CLASSIFY).
std::vector<LeafCounts> classifyCells(
    const LeafPassInput& in, ElementMode mode, const CaseInfos& cases);

/// Each leaf's first ids: node ids are corners, then edges, then centres, each group in
/// slab-major leaf order (slab_order.h); element ids per kind in the same order.
struct IdRanges
{
    std::vector<LeafCounts> base;  ///< per leaf (in tree order), the counts of the leaves before it
    LeafCounts total;
    std::vector<ElementCounts> layerEnds;  ///< VolumeMesh::layerEnds

    std::uint64_t nodes() const { return total.corners + total.edges + total.centres; }
};

/// @brief Exclusive scans of the counts in slab-major order of the leaves' `origins`: every id
/// depends only on the topology, and a slab of whole leaf layers owns contiguous ranges.
IdRanges idRanges(
    const std::vector<LeafCounts>& counts, const std::vector<openvdb::Coord>& origins);

/// @brief The mesh's arrays at their final sizes, and its node group counts.
/// @throw UsageError past 2^31 - 1 node or element ids.
VolumeMesh allocateMesh(const IdRanges& ranges);

/// The first node id of each voxel's corner and of its first crossing edge, on the cell mask's
/// topology; unset voxels hold the maximum.
struct NodeIdTrees
{
    openvdb::UInt32Tree corners{std::numeric_limits<std::uint32_t>::max()};
    openvdb::UInt32Tree firstEdges{std::numeric_limits<std::uint32_t>::max()};
};

/// @brief Numbers the nodes and writes their world positions into `mesh` (NUMBER).
/// @throw std::logic_error if the id trees' leaves do not follow the cell mask's.
std::unique_ptr<NodeIdTrees> numberNodes(const LeafPassInput& in, const openvdb::MaskTree& cellMask,
    double sdf, const CaseInfos& cases, const IdRanges& ranges, const ScanGeometry& geometry,
    VolumeMesh& mesh);

/// @brief Writes every element into its slot of `mesh` (EMIT); `mirrored`: the geometry's
/// determinant is negative, so each element's orientation is reversed to stay positive.
void emitElements(const LeafPassInput& in, ElementMode mode, const CaseInfos& cases,
    const IdRanges& ranges, const NodeIdTrees& ids, bool mirrored, VolumeMesh& mesh);

/// @brief allocateMesh, numberNodes and emitElements (NUMBER, EMIT) over the leaves of
/// `in.cells`, which manages `cellMask`: the mesh of the cells `ranges` counted.
VolumeMesh buildMesh(const LeafPassInput& in, const openvdb::MaskTree& cellMask,
    const MeshParams& params, const CaseInfos& cases, const IdRanges& ranges,
    const ScanGeometry& geometry);

/// @brief The inside mask, then the cell mask (INSIDE_MASK, CELL_MASK).
openvdb::MaskTree::Ptr cellMaskOf(const Scan& scan, const MeshParams& params);

/// @brief The checks of counted ids and memory before the mesh is allocated.
/// @throw UsageError past params.idLimit; MemoryLimitError past params.maxMemoryBytes.
void requireMeshFits(const IdRanges& ranges, const Scan& scan, const MeshParams& params);

/// @brief What meshScan checks first.
/// @throw std::invalid_argument without a grid; ParameterError; EmptyMeshError when the
/// scan's background is inside.
void requireMeshable(const Scan& scan, const MeshParams& params);

/// @brief The cell mesher (every mode but voxel): the kernels above in order.
/// @param threadSlotsSeen optional, for tests: see LeafPassInput.
VolumeMesh meshCells(const Scan& scan, const MeshParams& params,
    std::atomic<std::uint64_t>* threadSlotsSeen = nullptr);

/// @brief Voxel mode (mesh_voxels.cpp).
VolumeMesh meshVoxels(const Scan& scan, const MeshParams& params);

}  // namespace vdbmesh::detail
