#include "vdbmesh/mesh/id_limit.h"

#include "vdbmesh/util/errors.h"

namespace vdbmesh {

void
requireIdsWithin(std::uint64_t nodes, std::uint64_t elements, const IdLimit& limit)
{
    if (limit.most > kMaxMeshIds) {
        requireIdsWithin(nodes, elements, IdLimit{});  // the ids' own limit comes first
        return;
    }
    if (nodes <= limit.most && elements <= limit.most) return;
    throw UsageError("the mesh would have " + std::to_string(nodes) + " nodes and " +
        std::to_string(elements) + " elements, more than the " + std::to_string(limit.most) +
        " of " + limit.setBy + "; raise {prepare.iso} or crop the scan with {prepare.roiIndex}");
}

}  // namespace vdbmesh
