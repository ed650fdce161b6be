// One slab's mesh (docs/design.md §10): the cells of its layers and of the ghost layers around
// them, meshed as the unsliced mesher meshes them but numbered on their own, and which of
// its ids and elements the slab owns.
#pragma once

#include "improve/slab_scope.h"
#include "mesher/mesher_kernels.h"
#include "slabs/slab_plan.h"

#include <cstdint>
#include <vector>

namespace vdbmesh::detail {

struct SlabMesh
{
    /// Ids in the mesher's groups and order over the slab's leaves alone: the leaves whose
    /// origin z is in [ghostBegin, ghostEnd) with their cells, and those of the layer above
    /// with their nodes only (the top cells' upper corners and edges).
    VolumeMesh mesh;
    /// The owned hexes and corner and edge nodes (ids of `mesh`), for the improvement.
    SlabScope scope;
    std::uint64_t centreBegin = 0, centreEnd = 0;  ///< the owned centre nodes
    /// The z of each of mesh.layerEnds' layers, and the first owned and the first above them.
    std::vector<int> layerZ;
    std::size_t firstOwnedLayer = 0, firstLayerAbove = 0;
};

/// @brief The mesh of `slab` with `ghostCells` (rounded up to whole layers) on both sides.
SlabMesh meshSlab(const Scan& scan, const MeshParams& params, const openvdb::MaskTree& cellMask,
    const CaseInfos& cases, const Slab& slab, int ghostCells);

}  // namespace vdbmesh::detail
