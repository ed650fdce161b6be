// Gmsh MSH 4.1, binary (gmsh.info/doc/texinfo/gmsh.html#MSH-file-format). One volume entity
// per label (one in all for an unlabelled mesh), each its own physical group, so that Gmsh,
// FEniCS's gmshio or meshio see the labels as cell tags. Element tags are the .inp's ids.
#include "write/exchange_writers.h"

#include "vdbmesh/prepare/label_names.h"

#include <algorithm>
#include <cstdint>
#include <map>

namespace vdbmesh::detail {

namespace {

// Gmsh's node order of the quadratic elements, as positions in our ABAQUS-ordered mid-edge
// lists: Gmsh numbers a hex's edges 01 03 04 12 15 23 26 37 45 47 56 67, a tet's 01 12 20 30
// 32 31, a pyramid's 01 03 04 12 14 23 24 34.
constexpr int kGmshHexMidEdges[12] = {0, 3, 8, 1, 9, 2, 10, 11, 4, 7, 5, 6};
constexpr int kGmshTetMidEdges[6] = {0, 1, 2, 3, 5, 4};
constexpr int kGmshPyramidMidEdges[8] = {0, 3, 4, 1, 5, 2, 6, 7};

struct ElementKind
{
    int gmshType;
    int corners;
    const std::vector<std::uint32_t>* cornerIds;
    int mids;
    const std::vector<std::uint32_t>* midIds;
    const int* midOrder;
    std::uint64_t first;  // index of its first element in written order
    std::uint64_t count;
};

}  // namespace

void
writeGmsh(TextOutput& out, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    const bool q = mesh.quadratic();
    const std::vector<ElementKind> kinds = {
        {q ? 17 : 5, 8, &mesh.hexes, q ? 12 : 0, &mesh.hexMidEdges, kGmshHexMidEdges, 0,
            mesh.hexCount()},
        {q ? 11 : 4, 4, &mesh.tets, q ? 6 : 0, &mesh.tetMidEdges, kGmshTetMidEdges, mesh.hexCount(),
            mesh.tetCount()},
        {q ? 19 : 7, 5, &mesh.pyramids, q ? 8 : 0, &mesh.pyramidMidEdges, kGmshPyramidMidEdges,
            mesh.hexCount() + mesh.tetCount(), mesh.pyramidCount()},
    };
    // Entities: the labels present, ascending; entity tag i + 1, physical tag the label.
    std::vector<std::int32_t> labels = mesh.elementLabel;
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    const bool labelled = !labels.empty();
    if (!labelled) labels.push_back(1);
    auto entityOf = [&](std::uint64_t element) {
        if (!labelled) return 1;
        return int(std::lower_bound(labels.begin(), labels.end(), mesh.elementLabel[element]) -
                   labels.begin()) +
            1;
    };

    out.put("$MeshFormat\n4.1 1 8\n");
    putRaw(out, std::int32_t(1));  // tells the reader the byte order
    out.put("\n$EndMeshFormat\n");

    out.put("$PhysicalNames\n" + std::to_string(labels.size()) + "\n");
    for (const auto l : labels) {
        const std::string name = labelled ? labelSetName(l, options.labelSetNames) : "ALL";
        out.put("3 " + std::to_string(l) + " \"" + name + "\"\n");
    }
    out.put("$EndPhysicalNames\n");

    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (std::uint64_t n = 0; n < mesh.nodeCount(); ++n) {
        for (int a = 0; a < 3; ++a) {
            const double v = mesh.nodes[3 * n + a];
            lo[a] = n == 0 ? v : std::min(lo[a], v);
            hi[a] = n == 0 ? v : std::max(hi[a], v);
        }
    }
    out.put("$Entities\n");
    for (const std::uint64_t count :
        {std::uint64_t(0), std::uint64_t(0), std::uint64_t(0), std::uint64_t(labels.size())})
        putRaw(out, count);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        putRaw(out, std::int32_t(i + 1));
        for (int a = 0; a < 3; ++a) putRaw(out, lo[a]);
        for (int a = 0; a < 3; ++a) putRaw(out, hi[a]);
        putRaw(out, std::uint64_t(1));  // one physical tag
        putRaw(out, std::int32_t(labels[i]));
        putRaw(out, std::uint64_t(0));  // no bounding surfaces
    }
    out.put("\n$EndEntities\n");

    // All nodes in one block of the first entity (a node may be used by any entity's elements).
    const std::uint64_t nodes = mesh.nodeCount();
    out.put("$Nodes\n");
    for (const std::uint64_t v :
        {std::uint64_t(nodes ? 1 : 0), nodes, std::uint64_t(nodes ? 1 : 0), nodes})
        putRaw(out, v);
    if (nodes) {
        putRaw(out, std::int32_t(3));
        putRaw(out, std::int32_t(1));
        putRaw(out, std::int32_t(0));  // not parametric
        putRaw(out, nodes);
        for (std::uint64_t n = 1; n <= nodes; ++n) putRaw(out, n);
        out.put(
            reinterpret_cast<const char*>(mesh.nodes.data()), mesh.nodes.size() * sizeof(double));
    }
    out.put("\n$EndNodes\n");

    // One block per (entity, element type), in entity order.
    struct Block
    {
        int entity;
        const ElementKind* kind;
        std::vector<std::uint64_t> elements;  // in written order
    };
    std::map<std::pair<int, int>, Block> blocks;
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        for (std::uint64_t e = 0; e < kinds[k].count; ++e) {
            const int entity = entityOf(kinds[k].first + e);
            auto& b = blocks[{entity, int(k)}];
            b.entity = entity;
            b.kind = &kinds[k];
            b.elements.push_back(e);
        }
    }
    const std::uint64_t elements = mesh.elementCount();
    out.put("$Elements\n");
    for (const std::uint64_t v :
        {std::uint64_t(blocks.size()), elements, std::uint64_t(elements ? 1 : 0), elements})
        putRaw(out, v);
    for (const auto& [key, b] : blocks) {
        const ElementKind& k = *b.kind;
        putRaw(out, std::int32_t(3));
        putRaw(out, std::int32_t(b.entity));
        putRaw(out, std::int32_t(k.gmshType));
        putRaw(out, std::uint64_t(b.elements.size()));
        for (const std::uint64_t e : b.elements) {
            putRaw(out, k.first + e + 1);
            for (int i = 0; i < k.corners; ++i)
                putRaw(out, std::uint64_t((*k.cornerIds)[k.corners * e + i]) + 1);
            for (int i = 0; i < k.mids; ++i)
                putRaw(out, std::uint64_t((*k.midIds)[k.mids * e + k.midOrder[i]]) + 1);
        }
    }
    out.put("\n$EndElements\n");
}

}  // namespace vdbmesh::detail
