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

constexpr int kLinearGmshType[3] = {5, 4, 7};

// The elements of a labelled or quadratic mesh: one block per (entity, element type), in
// entity order.
void
putLabelledOrQuadraticElements(
    TextOutput& out, const VolumeMesh& mesh, const std::vector<std::int32_t>& labels, bool labelled)
{
    const bool q = mesh.quadratic();
    const std::vector<ElementKind> kinds = {
        {q ? 17 : kLinearGmshType[0], 8, &mesh.hexes, q ? 12 : 0, &mesh.hexMidEdges,
            kGmshHexMidEdges, 0, mesh.hexCount()},
        {q ? 11 : kLinearGmshType[1], 4, &mesh.tets, q ? 6 : 0, &mesh.tetMidEdges, kGmshTetMidEdges,
            mesh.hexCount(), mesh.tetCount()},
        {q ? 19 : kLinearGmshType[2], 5, &mesh.pyramids, q ? 8 : 0, &mesh.pyramidMidEdges,
            kGmshPyramidMidEdges, mesh.hexCount() + mesh.tetCount(), mesh.pyramidCount()},
    };
    auto entityOf = [&](std::uint64_t element) {
        if (!labelled) return 1;
        return int(std::lower_bound(labels.begin(), labels.end(), mesh.elementLabel[element]) -
                   labels.begin()) +
            1;
    };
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
}

}  // namespace

void
writeGmsh(TextOutput& out, const MeshBlocks& blocks, const VolumeMesh* whole,
    const MeshFileOptions& options)
{
    const bool q = whole && whole->quadratic();
    // Entities: the labels present, ascending; entity tag i + 1, physical tag the label.
    std::vector<std::int32_t> labels;
    if (whole) labels = whole->elementLabel;
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    const bool labelled = !labels.empty();
    if (!labelled) labels.push_back(1);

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
    blocks.forEachNodes([&](std::uint64_t first, const std::vector<double>& xyz) {
        for (std::uint64_t n = 0; 3 * n < xyz.size(); ++n) {
            for (int a = 0; a < 3; ++a) {
                const double v = xyz[3 * n + a];
                lo[a] = first + n == 0 ? v : std::min(lo[a], v);
                hi[a] = first + n == 0 ? v : std::max(hi[a], v);
            }
        }
    });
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
    const std::uint64_t nodes = blocks.nodes;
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
        blocks.forEachNodes([&](std::uint64_t, const std::vector<double>& xyz) {
            out.put(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(double));
        });
    }
    out.put("\n$EndNodes\n");

    const std::uint64_t counts[3] = {
        blocks.elements.hexes, blocks.elements.tets, blocks.elements.pyramids};
    const std::uint64_t elements = counts[0] + counts[1] + counts[2];
    out.put("$Elements\n");
    if (labelled || q) {
        putLabelledOrQuadraticElements(out, *whole, labels, labelled);
    } else {
        // One block per element type of the one entity, read a block of the mesh at a time.
        const int types = int(counts[0] > 0) + int(counts[1] > 0) + int(counts[2] > 0);
        for (const std::uint64_t v :
            {std::uint64_t(types), elements, std::uint64_t(elements ? 1 : 0), elements})
            putRaw(out, v);
        std::uint64_t firstTag = 1;
        for (int k = 0; k < 3; ++k) {
            if (counts[k] == 0) continue;
            putRaw(out, std::int32_t(3));
            putRaw(out, std::int32_t(1));
            putRaw(out, std::int32_t(kLinearGmshType[k]));
            putRaw(out, counts[k]);
            const std::size_t per = std::size_t(kCornersOfKind[k]);
            blocks.forEachElements(
                k, [&](std::uint64_t first, const std::vector<std::uint32_t>& ids) {
                    for (std::size_t e = 0; e * per < ids.size(); ++e) {
                        putRaw(out, firstTag + first + e);
                        for (std::size_t i = 0; i < per; ++i)
                            putRaw(out, std::uint64_t(ids[per * e + i]) + 1);
                    }
                });
            firstTag += counts[k];
        }
    }
    out.put("\n$EndElements\n");
}

}  // namespace vdbmesh::detail
