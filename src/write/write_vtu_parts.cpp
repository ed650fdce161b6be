// A raw .vtu from the slabs' parts (write_mesh_parts.h): the arrays' sizes follow from the
// counts, so the XML goes first; then each array's byte count and its bytes a part at a time,
// the offsets, types and kinds made a block at a time.
#include "write/write_mesh_parts.h"

#include "write/vtu_layout.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace vdbmesh::detail {

namespace {

constexpr std::uint8_t kVtkTypeOfKind[3] = {VTK_HEXAHEDRON, VTK_TETRA, VTK_PYRAMID};
constexpr std::uint64_t kBlock = 1 << 20;  // cells per block of the made arrays

template<typename T>
void
putValues(TextOutput& out, const std::vector<T>& values)
{
    out.put(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

void
putByteCount(TextOutput& out, std::uint64_t bytes)
{
    out.put(reinterpret_cast<const char*>(&bytes), sizeof bytes);
}

// fn(kind, first cell of the block within the kind, cells in it) over every kind's cells.
template<typename Fn>
void
forEachCellBlock(const std::uint64_t (&counts)[3], Fn&& fn)
{
    for (int k = 0; k < 3; ++k) {
        for (std::uint64_t e = 0; e < counts[k]; e += kBlock)
            fn(k, e, std::min(kBlock, counts[k] - e));
    }
}

template<typename Offset>
void
putOffsets(TextOutput& out, const std::uint64_t (&counts)[3])
{
    std::uint64_t firstNode[3] = {0, 8 * counts[0], 8 * counts[0] + 4 * counts[1]};
    std::vector<Offset> block;
    forEachCellBlock(counts, [&](int k, std::uint64_t e, std::uint64_t n) {
        block.resize(n);
        const std::uint64_t per = std::uint64_t(kCornersOfKind[k]);
        for (std::uint64_t i = 0; i < n; ++i) block[i] = Offset(firstNode[k] + (e + i + 1) * per);
        putValues(out, block);
    });
}

}  // namespace

void
writeVtuParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    const ElementCounts e = parts.elementCounts();
    const std::uint64_t counts[3] = {e.hexes, e.tets, e.pyramids};
    const std::uint64_t cells = e.hexes + e.tets + e.pyramids,
                        connectivity = 8 * e.hexes + 4 * e.tets + 5 * e.pyramids;
    writeMeshFile(path, parts.nodeCount(), cells, options, [&](TextOutput& out) {
        VtuLayout layout;
        layout.points = parts.nodeCount();
        layout.cells = cells;
        layout.offsets32 = connectivity <= std::numeric_limits<std::uint32_t>::max();
        const std::uint64_t arrays[] = {24 * layout.points, 4 * connectivity,
            (layout.offsets32 ? 4 : 8) * cells, cells, cells, cells};
        for (const std::uint64_t bytes : arrays) layout.arrayBytes.push_back(8 + bytes);
        out.put(vtuXml(layout, options));

        putByteCount(out, arrays[0]);
        parts.forEachNodes(
            [&](std::uint64_t, const std::vector<double>& xyz) { putValues(out, xyz); });
        putByteCount(out, arrays[1]);
        for (int k = 0; k < 3; ++k) {
            parts.forEachElements(k,
                [&](std::uint64_t, const std::vector<std::uint32_t>& ids) { putValues(out, ids); });
        }
        putByteCount(out, arrays[2]);
        if (layout.offsets32)
            putOffsets<std::uint32_t>(out, counts);
        else
            putOffsets<std::int64_t>(out, counts);
        std::vector<std::uint8_t> block;
        const auto putPerCell = [&](const std::uint8_t(&perKind)[3]) {
            forEachCellBlock(counts, [&](int k, std::uint64_t, std::uint64_t n) {
                block.assign(n, perKind[k]);
                putValues(out, block);
            });
        };
        putByteCount(out, arrays[3]);
        putPerCell(kVtkTypeOfKind);
        putByteCount(out, arrays[4]);
        putPerCell({0, 1, 2});
        putByteCount(out, arrays[5]);
        for (int k = 0; k < 3; ++k)
            parts.forEachCases(k, [&](const std::vector<std::uint8_t>& c) { putValues(out, c); });
        out.put("\n  </AppendedData>\n</VTKFile>\n");
    });
}

}  // namespace vdbmesh::detail
