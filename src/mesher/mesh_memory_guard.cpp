#include "vdbmesh/mesher/mesh_memory_guard.h"

#include <string>

namespace vdbmesh {

std::uint64_t
estimateMeshBytes(
    std::uint64_t nodes, std::uint64_t hexes, std::uint64_t tets, std::uint64_t pyramids)
{
    // Per node: coordinates, and their copy in the quality pass.
    const std::uint64_t perNode = 24 + 24;
    // Per element: connectivity and case; face records (24 bytes a face); quality measures,
    // corners and type (about 150 bytes); the .vtu writer's 64-bit connectivity and offsets.
    const std::uint64_t perHex = 33 + 6 * 24 + 150 + 8 * 8 + 10;
    const std::uint64_t perTet = 17 + 4 * 24 + 150 + 4 * 8 + 10;
    const std::uint64_t perPyramid = 21 + 150 + 5 * 8 + 10;
    return nodes * perNode + hexes * perHex + tets * perTet + pyramids * perPyramid;
}

void
requireMeshMemory(std::uint64_t nodes, std::uint64_t hexes, std::uint64_t tets,
    std::uint64_t pyramids, std::uint64_t limit)
{
    if (limit == 0) return;
    const std::uint64_t need = estimateMeshBytes(nodes, hexes, tets, pyramids);
    if (need <= limit) return;
    auto mib = [](std::uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
    throw MemoryLimitError("the mesh (" + std::to_string(nodes) + " nodes, " +
            std::to_string(hexes + tets + pyramids) + " elements) needs about " + mib(need) +
            ", more than the limit of " + mib(limit) +
            " ({mesh.maxMemoryBytes}; raise it, raise {prepare.iso} or crop the scan with "
            "{prepare.roiIndex})",
        need, limit);
}

}  // namespace vdbmesh
