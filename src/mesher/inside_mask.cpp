#include "vdbmesh/mesher/inside_mask.h"

#include "vdbmesh/mesher/inside_rule.h"

#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>

#include <memory>
#include <vector>

namespace vdbmesh {

openvdb::MaskTree::Ptr
buildInsideMask(const openvdb::FloatTree& tree, double iso, const openvdb::CoordBBox& scanBox)
{
    using MaskLeaf = openvdb::MaskTree::LeafNodeType;
    // Per-leaf slots filled in parallel, inserted serially in leaf order (docs/design.md §4).
    openvdb::tree::LeafManager<const openvdb::FloatTree> leaves(tree);
    std::vector<std::unique_ptr<MaskLeaf>> slots(leaves.leafCount());
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        for (auto it = range.begin(); it; ++it) {
            const float* v = it->buffer().data();
            auto mask = std::make_unique<MaskLeaf>(it->origin(), false);
            bool any = false;
            for (openvdb::Index n = 0; n < MaskLeaf::SIZE; ++n) {
                if (isInside(v[n], iso)) {
                    mask->setValueOn(n);
                    any = true;
                }
            }
            if (any) slots[it.pos()] = std::move(mask);
        }
    });
    auto mask = std::make_shared<openvdb::MaskTree>(false);
    for (auto& s : slots) {
        if (s) mask->addLeaf(s.release());
    }
    // Constant regions stored as tiles above leaf level.
    auto tile = tree.cbeginValueAll();
    tile.setMaxDepth(openvdb::FloatTree::ValueAllCIter::LEAF_DEPTH - 1);
    for (; tile; ++tile) {
        if (!isInside(*tile, iso)) continue;
        openvdb::CoordBBox box;
        tile.getBoundingBox(box);
        box.intersect(scanBox);
        if (!box.empty()) mask->fill(box, true, true);
    }
    mask->voxelizeActiveTiles();
    return mask;
}

// Every cell with an inside corner has its lowest corner within one voxel below an inside
// voxel, so dilating by one in all 26 directions reaches it.
openvdb::MaskTree::Ptr
buildCellMask(const openvdb::MaskTree& inside)
{
    auto cells = std::make_shared<openvdb::MaskTree>(inside);
    openvdb::tools::dilateActiveValues(
        *cells, 1, openvdb::tools::NN_FACE_EDGE_VERTEX, openvdb::tools::IGNORE_TILES);
    return cells;
}

}  // namespace vdbmesh
