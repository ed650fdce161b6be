// Which formats are written from the slabs' parts (write_mesh_parts.h), and the choice of writer.
#include "write/write_mesh_parts.h"

#include "util/path_suffix.h"

#include <stdexcept>

namespace vdbmesh::detail {

bool
writesFromParts(const std::string& path, const MeshFileOptions& options)
{
    if (endsWith(path, ".vtu")) return true;
    if (endsWith(path, ".inp")) return !options.model || options.model->loadCase == LoadCase::NONE;
    return false;
}

void
writeMeshParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    if (!writesFromParts(path, options))
        throw std::logic_error("writeMeshParts: " + path + " is written from the whole mesh");
    if (endsWith(path, ".vtu"))
        writeVtuParts(path, parts, options);
    else
        writeInpParts(path, parts, options);
}

}  // namespace vdbmesh::detail
