#include "slabs/slab_mesh.h"

#include "mesher/slab_order.h"

#include <algorithm>
#include <stdexcept>

namespace vdbmesh::detail {

namespace {

using MaskLeaf = openvdb::MaskTree::LeafNodeType;
constexpr int kLeafDim = int(MaskLeaf::DIM);

// The leaves of `cellMask` with origin z in [zBegin, zEnd): copies, 64 bytes each.
openvdb::MaskTree
leavesBetween(const openvdb::MaskTree& cellMask, int zBegin, int zEnd)
{
    openvdb::MaskTree slab;
    for (auto leaf = cellMask.cbeginLeaf(); leaf; ++leaf) {
        const int z = leaf->origin().z();
        if (z >= zBegin && z < zEnd) slab.addLeaf(new MaskLeaf(*leaf));
    }
    return slab;
}

}  // namespace

SlabMesh
meshSlab(const Scan& scan, const MeshParams& params, const openvdb::MaskTree& cellMask,
    const CaseInfos& cases, const Slab& slab, int ghostCells)
{
    const int ghost = kLeafDim * ((ghostCells + kLeafDim - 1) / kLeafDim);
    const int ghostBegin = slab.zBegin - ghost, ghostEnd = slab.zEnd + ghost;
    const openvdb::MaskTree cells = leavesBetween(cellMask, ghostBegin, ghostEnd + kLeafDim);
    const CellMaskManager leaves(cells);
    LeafPassInput in{scan.grid->tree(), leaves, params.iso, params.progress, nullptr};
    in.elementZEnd = ghostEnd;

    const std::vector<LeafCounts> counts = classifyCells(in, params.mode, cases);
    const std::vector<openvdb::Coord> origins = leafOrigins(leaves);
    const IdRanges ranges = idRanges(counts, origins);
    SlabMesh s;
    s.mesh = buildMesh(in, cells, params, cases, ranges, scan.geometry);

    // What the leaves below the owned ones and the owned ones hold.
    LeafCounts below, owned;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const int z = origins[i].z();
        LeafCounts* into = z < slab.zBegin ? &below : z < slab.zEnd ? &owned : nullptr;
        if (!into) continue;
        into->corners += counts[i].corners;
        into->edges += counts[i].edges;
        into->centres += counts[i].centres;
        into->hexes += counts[i].hexes;
    }
    const LeafCounts& total = ranges.total;
    s.scope.cornerBegin = below.corners;
    s.scope.cornerEnd = below.corners + owned.corners;
    s.scope.edgeBegin = total.corners + below.edges;
    s.scope.edgeEnd = s.scope.edgeBegin + owned.edges;
    s.centreBegin = total.corners + total.edges + below.centres;
    s.centreEnd = s.centreBegin + owned.centres;
    s.scope.hexBegin = below.hexes;
    s.scope.hexEnd = below.hexes + owned.hexes;

    for (const openvdb::Coord& o : origins) s.layerZ.push_back(o.z());
    std::sort(s.layerZ.begin(), s.layerZ.end());
    s.layerZ.erase(std::unique(s.layerZ.begin(), s.layerZ.end()), s.layerZ.end());
    if (s.layerZ.size() != s.mesh.layerEnds.size())
        throw std::logic_error("a slab's layers do not match its mesh's layer ends");
    s.firstOwnedLayer = std::size_t(
        std::lower_bound(s.layerZ.begin(), s.layerZ.end(), slab.zBegin) - s.layerZ.begin());
    s.firstLayerAbove = std::size_t(
        std::lower_bound(s.layerZ.begin(), s.layerZ.end(), slab.zEnd) - s.layerZ.begin());
    return s;
}

}  // namespace vdbmesh::detail
