// A linear .inp from the slabs' parts (write_mesh_parts.h): the nodes and elements a part at a
// time, then the sets, whose members the FE model already holds.
#include "write/inp_mesh_lines.h"
#include "write/inp_model_writer.h"
#include "write/write_mesh_parts.h"

namespace vdbmesh::detail {

void
writeInpParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    const ElementCounts counts = parts.elementCounts();
    const std::uint64_t elements = counts.hexes + counts.tets + counts.pyramids;
    writeMeshFile(path, parts.nodeCount(), elements, options, [&](TextOutput& out) {
        const MeshBlocks blocks = parts.blocks();
        putInpHeading(out, options);
        putInpNodes(out, blocks);
        putLinearInpElements(out, blocks, options.dialect == InpDialect::CALCULIX);
        putAllElementSet(out, counts);
        putSurfaceNodeRange(out, parts.cornerNodes, parts.edgeNodes);
        if (options.model) writeFeSets(out, *options.model);
    });
}

}  // namespace vdbmesh::detail
