// Which formats are written from the slabs' parts (write_mesh_parts.h), and the choice of writer:
// .vtu and .inp have their own, Gmsh's reads MeshBlocks whatever it is given.
#include "write/write_mesh_parts.h"

#include "util/path_suffix.h"
#include "write/exchange_writers.h"

#include <stdexcept>

namespace vdbmesh::detail {

bool
writesFromParts(const std::string& path, const MeshFileOptions& options)
{
    if (endsWith(path, ".vtu")) return true;
    if (endsWith(path, ".inp")) return !options.model || options.model->loadCase == LoadCase::NONE;
    if (endsWith(path, ".msh")) return true;
    return false;
}

void
writeMeshParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    if (!writesFromParts(path, options))
        throw std::logic_error("writeMeshParts: " + path + " is written from the whole mesh");
    if (endsWith(path, ".vtu")) {
        writeVtuParts(path, parts, options);
    } else if (endsWith(path, ".inp")) {
        writeInpParts(path, parts, options);
    } else {
        const ElementCounts e = parts.elementCounts();
        writeMeshFile(path, parts.nodeCount(), e.hexes + e.tets + e.pyramids, options,
            [&](TextOutput& out) { writeGmsh(out, parts.blocks(), nullptr, options); });
    }
}

}  // namespace vdbmesh::detail
