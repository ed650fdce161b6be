// PipelineResult's mesh wherever it is (vdbmesh.h): in memory, or in the slabs' parts on disk.
#include "vdbmesh/vdbmesh.h"

#include "slabs/slab_parts.h"

namespace vdbmesh {

MeshSizes
PipelineResult::meshSizes() const
{
    MeshSizes s;
    s.cornerNodes = mesh.cornerNodes;
    s.edgeNodes = mesh.edgeNodes;
    s.centreNodes = mesh.centreNodes;
    s.midEdgeNodes = mesh.midEdgeKeys.size();
    s.transitionFaces = mesh.transitionFaces;
    if (meshParts) {
        const ElementCounts e = meshParts->elementCounts();
        s.nodes = meshParts->nodeCount();
        s.hexes = e.hexes;
        s.tets = e.tets;
        s.pyramids = e.pyramids;
    } else {
        s.nodes = mesh.nodeCount();
        s.hexes = mesh.hexCount();
        s.tets = mesh.tetCount();
        s.pyramids = mesh.pyramidCount();
    }
    return s;
}

void
assembleMesh(PipelineResult& result)
{
    if (!result.meshParts) return;
    result.mesh = result.meshParts->assemble();
    result.meshParts.reset();
}

}  // namespace vdbmesh
