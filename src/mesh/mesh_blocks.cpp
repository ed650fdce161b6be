#include "vdbmesh/mesh/mesh_blocks.h"

namespace vdbmesh {

MeshBlocks
wholeMeshBlocks(const VolumeMesh& mesh)
{
    MeshBlocks blocks;
    blocks.nodes = mesh.nodeCount();
    blocks.elements = {mesh.hexCount(), mesh.tetCount(), mesh.pyramidCount()};
    blocks.forEachNodes = [&mesh](const MeshBlocks::Nodes& fn) { fn(0, mesh.nodes); };
    blocks.forEachElements = [&mesh](int kind, const MeshBlocks::Elements& fn) {
        fn(0, kind == 0 ? mesh.hexes : kind == 1 ? mesh.tets : mesh.pyramids);
    };
    return blocks;
}

}  // namespace vdbmesh
