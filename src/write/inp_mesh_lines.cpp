#include "write/inp_mesh_lines.h"

namespace vdbmesh::detail {

namespace {

constexpr const char* kElementSetOfKind[3] = {"HEX", "TET", "PYR"};

}  // namespace

void
putInpHeading(TextOutput& out, const MeshFileOptions& options)
{
    out.put("*HEADING\n");
    for (const auto& line : options.heading) out.put(line + "\n");
}

void
putInpNodes(TextOutput& out, const MeshBlocks& blocks)
{
    out.put("*NODE, NSET=NALL\n");
    blocks.forEachNodes([&](std::uint64_t first, const std::vector<double>& xyz) {
        out.putInParallel(
            xyz.size() / 3, [&](TextChunk& text, std::uint64_t begin, std::uint64_t end) {
                for (std::uint64_t n = begin; n < end; ++n) {
                    text.putUnsigned(first + n + 1);
                    for (int a = 0; a < 3; ++a) {
                        text.put(", ", 2);
                        text.putDouble(xyz[3 * n + a]);
                    }
                    text.put('\n');
                }
            });
    });
}

void
putInpElementHeader(TextOutput& out, int kind, bool quadratic, bool calculix)
{
    const char* linear[3] = {"C3D8", "C3D4", calculix ? "C3D8" : "C3D5"};
    const char* type = quadratic ? (kind == 1 ? "C3D10" : "C3D20R") : linear[kind];
    out.put(std::string("*ELEMENT, TYPE=") + type + ", ELSET=" + kElementSetOfKind[kind] + "\n");
}

void
linearInpNodes(int kind, const std::uint32_t* corners, bool calculix, InpNodeList& nodes)
{
    const int n = kCornersOfKind[kind];
    nodes.assign(corners, corners + n);
    if (kind == 2 && calculix) nodes.insert(nodes.end(), {corners[4], corners[4], corners[4]});
}

void
putLinearInpElements(TextOutput& out, const MeshBlocks& blocks, bool calculix)
{
    const std::uint64_t counts[3] = {
        blocks.elements.hexes, blocks.elements.tets, blocks.elements.pyramids};
    std::uint64_t firstId = 1;
    for (int kind = 0; kind < 3; ++kind) {
        if (counts[kind] == 0) continue;
        putInpElementHeader(out, kind, false, calculix);
        const std::uint64_t per = std::uint64_t(kCornersOfKind[kind]);
        blocks.forEachElements(
            kind, [&](std::uint64_t first, const std::vector<std::uint32_t>& ids) {
                putInpElementLines(out, firstId + first, ids.size() / per,
                    [&](std::uint64_t e, InpNodeList& nodes) {
                        linearInpNodes(kind, &ids[per * e], calculix, nodes);
                    });
            });
        firstId += counts[kind];
    }
}

void
putAllElementSet(TextOutput& out, const ElementCounts& counts)
{
    out.put("*ELSET, ELSET=ALL\n");
    std::string sets;
    const std::uint64_t perKind[3] = {counts.hexes, counts.tets, counts.pyramids};
    for (int kind = 0; kind < 3; ++kind) {
        if (perKind[kind]) sets += std::string(sets.empty() ? "" : ", ") + kElementSetOfKind[kind];
    }
    out.put(sets + "\n");
}

void
putSurfaceNodeRange(TextOutput& out, std::uint64_t cornerNodes, std::uint64_t edgeNodes)
{
    if (edgeNodes == 0) return;
    out.put("*NSET, NSET=SURFACE, GENERATE\n");
    out.putUnsigned(cornerNodes + 1);
    out.put(", ", 2);
    out.putUnsigned(cornerNodes + edgeNodes);
    out.put(", 1\n");
}

}  // namespace vdbmesh::detail
