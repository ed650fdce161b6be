#include "write/surface_elements.h"

#include <algorithm>
#include <stdexcept>

namespace vdbmesh::detail {

SurfaceElements
surfaceElements(const MeshBlocks& blocks, const std::vector<ElementFace>& faces)
{
    std::vector<std::uint32_t> owners;
    for (const ElementFace& f : faces) {
        if (!owners.empty() && f.element < owners.back())
            throw std::logic_error("surfaceElements: faces not sorted by element");
        if (owners.empty() || owners.back() != f.element) owners.push_back(f.element);
    }
    const std::uint64_t hexes = blocks.elements.hexes;
    if (!owners.empty() && owners.back() >= hexes + blocks.elements.tets)
        throw std::logic_error("surfaceElements: a face of a pyramid");

    SurfaceElements s;
    // The owners' corners, hexes then tets, in one pass over each kind's blocks.
    auto owner = owners.begin();
    for (int kind = 0; kind < 2; ++kind) {
        std::vector<std::uint32_t>& corners = kind == 0 ? s.mesh.hexes : s.mesh.tets;
        const std::uint64_t firstOfKind = kind == 0 ? 0 : hexes;
        const std::size_t per = std::size_t(kCornersOfKind[kind]);
        blocks.forEachElements(
            kind, [&](std::uint64_t first, const std::vector<std::uint32_t>& ids) {
                const std::uint64_t end = firstOfKind + first + ids.size() / per;
                for (; owner != owners.end() && *owner < end; ++owner) {
                    const std::uint32_t* c = &ids[per * (*owner - firstOfKind - first)];
                    corners.insert(corners.end(), c, c + per);
                }
            });
    }
    // Their nodes, ascending, and their positions in one pass over the node blocks.
    std::vector<std::uint32_t> nodes(s.mesh.hexes);
    nodes.insert(nodes.end(), s.mesh.tets.begin(), s.mesh.tets.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    s.mesh.nodes.reserve(3 * nodes.size());
    auto node = nodes.begin();
    blocks.forEachNodes([&](std::uint64_t first, const std::vector<double>& xyz) {
        const std::uint64_t end = first + xyz.size() / 3;
        for (; node != nodes.end() && *node < end; ++node) {
            const double* p = &xyz[3 * (*node - first)];
            s.mesh.nodes.insert(s.mesh.nodes.end(), p, p + 3);
        }
    });
    const auto renumber = [&](std::vector<std::uint32_t>& ids) {
        for (auto& v : ids)
            v = std::uint32_t(std::lower_bound(nodes.begin(), nodes.end(), v) - nodes.begin());
    };
    renumber(s.mesh.hexes);
    renumber(s.mesh.tets);
    s.faces.reserve(faces.size());
    for (const ElementFace& f : faces) {
        const auto at = std::lower_bound(owners.begin(), owners.end(), f.element);
        s.faces.push_back({std::uint32_t(at - owners.begin()), f.face});
    }
    return s;
}

}  // namespace vdbmesh::detail
