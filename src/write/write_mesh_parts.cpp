// Which formats are written from the slabs' parts (write_mesh_parts.h), and the choice of writer:
// .vtu and .inp have their own, Gmsh's reads MeshBlocks whatever it is given, and the surface's
// take the elements under the boundary faces.
#include "write/write_mesh_parts.h"

#include "util/path_suffix.h"
#include "write/exchange_writers.h"
#include "write/surface_elements.h"

#include <stdexcept>

namespace vdbmesh::detail {

bool
writesFromParts(const std::string& path, const MeshFileOptions& options)
{
    if (endsWith(path, ".vtu")) return true;
    if (endsWith(path, ".inp")) return !options.model || options.model->loadCase == LoadCase::NONE;
    if (endsWith(path, ".msh")) return true;
    // The surface's faces come from the FE model, which has them from the slabs.
    if (endsWith(path, ".stl") || endsWith(path, ".ply")) return options.model != nullptr;
    return false;
}

void
writeMeshParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    if (!writesFromParts(path, options))
        throw std::logic_error("writeMeshParts: " + path + " is written from the whole mesh");
    if (endsWith(path, ".vtu")) return writeVtuParts(path, parts, options);
    if (endsWith(path, ".inp")) return writeInpParts(path, parts, options);
    const ElementCounts e = parts.elementCounts();
    writeMeshFile(
        path, parts.nodeCount(), e.hexes + e.tets + e.pyramids, options, [&](TextOutput& out) {
            if (endsWith(path, ".msh")) {
                writeGmsh(out, parts.blocks(), nullptr, options);
                return;
            }
            const SurfaceElements surface =
                surfaceElements(parts.blocks(), options.model->boundaryFaces);
            if (endsWith(path, ".stl"))
                writeStl(out, surface.mesh, surface.faces, options);
            else
                writePly(out, surface.mesh, surface.faces, options);
        });
}

}  // namespace vdbmesh::detail
