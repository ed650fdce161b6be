#include "vdbmesh/mesher/classification_grids.h"

#include "vdbmesh/mesher/cube.h"
#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/mesher/inside_rule.h"

#include "write/vdb_file.h"

#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>

namespace vdbmesh {

openvdb::GridPtrVec
classificationGrids(const Scan& scan, double iso)
{
    const openvdb::FloatTree& tree = scan.grid->tree();
    const auto inside = buildInsideMask(tree, iso, scan.indexBox);

    auto insideGrid = openvdb::BoolGrid::create(
        std::make_shared<openvdb::BoolTree>(*inside, false, true, openvdb::TopologyCopy()));
    insideGrid->setName("inside");

    // Each cell's case from its 8 corners by the one inside rule; a debugging aid, so plain
    // accessor lookups rather than the mesher's leaf halos.
    auto cases = std::make_shared<openvdb::FloatTree>(0.0f);
    cases->topologyUnion(*buildCellMask(*inside));
    cases->voxelizeActiveTiles();
    openvdb::tree::LeafManager<openvdb::FloatTree> leaves(*cases);
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
        openvdb::tree::ValueAccessor<const openvdb::FloatTree> acc(tree);
        for (auto leaf = range.begin(); leaf; ++leaf) {
            for (openvdb::Index n = 0; n < openvdb::FloatTree::LeafNodeType::SIZE; ++n) {
                const openvdb::Coord c = leaf->offsetToGlobalCoord(n);
                unsigned cs = 0;
                for (int k = 0; k < kCubeCorners; ++k) {
                    const auto o = cornerOffset(k);
                    if (isInside(acc.getValue(c.offsetBy(o[0], o[1], o[2])), iso)) cs |= 1u << k;
                }
                if (cs)
                    leaf->setValueOn(n, float(cs));
                else
                    leaf->setValueOff(n, 0.0f);
            }
        }
    });
    cases->prune();
    auto caseGrid = openvdb::FloatGrid::create(cases);
    caseGrid->setName("cell_case");

    auto scanGrid = scan.grid->deepCopy();
    scanGrid->setName("scan");
    openvdb::GridPtrVec grids{scanGrid, insideGrid, caseGrid};
    for (auto& g : grids) g->setTransform(scan.grid->transform().copy());
    return grids;
}

void
writeClassificationGrids(const std::string& path, const Scan& scan, double iso)
{
    openvdb::initialize();
    detail::writeVdbFile(path, classificationGrids(scan, iso));
}

}  // namespace vdbmesh
