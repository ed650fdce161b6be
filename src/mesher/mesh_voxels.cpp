// `voxel` mode, the conventional baseline: every inside voxel becomes one hexahedron with
// corners at its centre +- half a spacing. Nodes sit on the dual lattice: node d is the point
// d - (0.5, 0.5, 0.5) in index space, shared by the voxels d - {0,1}^3. Same pass shape as the
// cell mesher: count per leaf, exclusive scan in slab-major order, write in place.
#include "mesher/mesher_kernels.h"
#include "mesher/slab_order.h"

#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/mesher/mesh_memory_guard.h"

#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>

#include <limits>
#include <stdexcept>

namespace vdbmesh::detail {

VolumeMesh
meshVoxels(const Scan& scan, const MeshParams& params)
{
    using openvdb::Coord;
    using openvdb::MaskTree;
    using openvdb::UInt32Tree;

    params.progress.start(Stage::INSIDE_MASK);
    auto inside = buildInsideMask(scan.grid->tree(), params.iso, scan.indexBox);
    // Dual nodes of inside voxels lie at v + {0,1}^3: dilating covers them (a superset).
    params.progress.start(Stage::NODE_MASK);
    MaskTree nodeMask(*inside);
    openvdb::tools::dilateActiveValues(
        nodeMask, 1, openvdb::tools::NN_FACE_EDGE_VERTEX, openvdb::tools::IGNORE_TILES);

    params.progress.start(Stage::NUMBER);
    openvdb::tree::LeafManager<const MaskTree> nodeLeaves(nodeMask);
    openvdb::tree::LeafManager<const MaskTree> voxelLeaves(*inside);
    auto used = [](const openvdb::tree::ValueAccessor<const MaskTree>& acc, const Coord& d) {
        for (int c = 0; c < 8; ++c) {
            const auto o = cornerOffset(c);
            if (acc.isValueOn(d.offsetBy(-o[0], -o[1], -o[2]))) return true;
        }
        return false;
    };
    // Counts per leaf in tree order, first ids by a scan in slab-major order (slab_order.h).
    std::vector<std::uint64_t> nodeBase(nodeLeaves.leafCount(), 0);
    tbb::parallel_for(nodeLeaves.leafRange(), [&](const auto& range) {
        openvdb::tree::ValueAccessor<const MaskTree> acc(*inside);
        for (auto it = range.begin(); it && !params.progress.cancelled(); ++it) {
            std::uint64_t n = 0;
            for (openvdb::Index i = 0; i < MaskTree::LeafNodeType::SIZE; ++i)
                n += used(acc, it->offsetToGlobalCoord(i));
            nodeBase[it.pos()] = n;
        }
    });
    std::uint64_t nodeCount = 0;
    for (const std::size_t l : slabMajorOrder(leafOrigins(nodeLeaves))) {
        const std::uint64_t n = nodeBase[l];
        nodeBase[l] = nodeCount;
        nodeCount += n;
    }
    const std::vector<openvdb::Coord> voxelOrigins = leafOrigins(voxelLeaves);
    std::vector<std::uint64_t> hexBase(voxelLeaves.leafCount(), 0);
    std::uint64_t hexCount = 0;
    std::vector<ElementCounts> layerEnds;
    const std::vector<std::size_t> voxelOrder = slabMajorOrder(voxelOrigins);
    for (std::size_t k = 0; k < voxelOrder.size(); ++k) {
        const std::size_t l = voxelOrder[k];
        hexBase[l] = hexCount;
        hexCount += voxelLeaves.leaf(l).onVoxelCount();
        if (k + 1 == voxelOrder.size() ||
            voxelOrigins[voxelOrder[k + 1]].z() != voxelOrigins[l].z())
            layerEnds.push_back({hexCount, 0, 0});
    }
    requireIdsWithin(nodeCount, hexCount, params.idLimit);
    requireMeshMemory({nodeCount, 0, hexCount, 0, 0}, scan.grid->memUsage(), params.memoryPlan,
        params.maxMemoryBytes);

    VolumeMesh mesh;
    mesh.cornerNodes = nodeCount;
    mesh.nodes.resize(3 * nodeCount);
    mesh.hexes.resize(8 * hexCount);
    mesh.hexCase.assign(hexCount, 255);
    mesh.layerEnds = std::move(layerEnds);
    UInt32Tree ids(std::numeric_limits<std::uint32_t>::max());
    ids.topologyUnion(nodeMask);
    openvdb::tree::LeafManager<UInt32Tree> idLeaves(ids);
    tbb::parallel_for(nodeLeaves.leafRange(), [&](const auto& range) {
        openvdb::tree::ValueAccessor<const MaskTree> acc(*inside);
        for (auto it = range.begin(); it && !params.progress.cancelled(); ++it) {
            auto& idLeaf = idLeaves.leaf(it.pos());
            if (idLeaf.origin() != it->origin())
                throw std::logic_error("id tree leaf order differs");
            std::uint64_t id = nodeBase[it.pos()];
            for (openvdb::Index i = 0; i < MaskTree::LeafNodeType::SIZE; ++i) {
                const Coord d = it->offsetToGlobalCoord(i);
                if (!used(acc, d)) continue;
                idLeaf.setValueOnly(i, std::uint32_t(id));
                const auto p = scan.geometry.indexToWorld(d.x() - 0.5, d.y() - 0.5, d.z() - 0.5);
                for (int a = 0; a < 3; ++a) mesh.nodes[3 * id + a] = p[a];
                ++id;
            }
        }
    });

    params.progress.start(Stage::EMIT);
    const bool mirrored = scan.geometry.determinant() < 0;
    tbb::parallel_for(voxelLeaves.leafRange(), [&](const auto& range) {
        openvdb::tree::ValueAccessor<const UInt32Tree> acc(ids);
        for (auto it = range.begin(); it && !params.progress.cancelled(); ++it) {
            std::uint64_t hex = hexBase[it.pos()];
            for (auto v = it->cbeginValueOn(); v; ++v) {
                const Coord c0 = v.getCoord();
                std::uint32_t* out = &mesh.hexes[8 * hex++];
                for (int i = 0; i < 8; ++i) {
                    const auto o = cornerOffset(kHexNodeOrder[i]);
                    out[i] = acc.getValue(c0.offsetBy(o[0], o[1], o[2]));
                }
                if (mirrored) {
                    for (int i = 0; i < 4; ++i) std::swap(out[i], out[i + 4]);
                }
            }
        }
    });
    params.progress.checkCancel();  // a cancel skips the leaves left, so the mesh is not whole
    return mesh;
}

}  // namespace vdbmesh::detail
