#include "mesh/mesh_elements.h"

#include <limits>
#include <stdexcept>

namespace vdbmesh::detail {

NodeElements::NodeElements(const MeshElements& mesh) : first(mesh.mesh().nodeCount() + 1, 0)
{
    if (mesh.count() > std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("more than 2^32 - 1 elements to index by node");
    for (std::uint64_t e = 0; e < mesh.count(); ++e) {
        for (int i = 0; i < mesh.size(e); ++i) ++first[mesh.nodes(e)[i] + 1];
    }
    for (std::size_t v = 0; v + 1 < first.size(); ++v) first[v + 1] += first[v];
    elements.resize(first.back());
    std::vector<std::uint64_t> fill(first.begin(), first.end() - 1);
    for (std::uint64_t e = 0; e < mesh.count(); ++e) {
        for (int i = 0; i < mesh.size(e); ++i)
            elements[fill[mesh.nodes(e)[i]]++] = std::uint32_t(e);
    }
}

}  // namespace vdbmesh::detail
