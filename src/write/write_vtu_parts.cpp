// A .vtu from the slabs' parts (write_mesh_parts.h): each appended array's bytes are made a part
// or a block at a time, the offsets, types and kinds from the counts. Raw, the arrays' sizes
// follow from the counts, so the XML goes first and the bytes straight after it. Compressed,
// the sizes are known only once every array is deflated: the blocks wait in a scratch file
// beside the parts' until the XML is written, then are copied after it.
#include "write/write_mesh_parts.h"

#include "write/vtu_compression.h"
#include "write/vtu_layout.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

namespace vdbmesh::detail {

namespace {

constexpr std::uint8_t kVtkTypeOfKind[3] = {VTK_HEXAHEDRON, VTK_TETRA, VTK_PYRAMID};
constexpr std::uint8_t kKindOfKind[3] = {0, 1, 2};
constexpr std::uint64_t kBlock = 1 << 20;       // cells per block of the made arrays
constexpr std::uint64_t kCopyBytes = 64 << 20;  // compressed bytes copied at a time
constexpr int kArrays = 6;                      // points, connectivity, offsets, types, kind, case

using Put = std::function<void(const char*, std::uint64_t)>;

template<typename T>
void
putValues(const Put& put, const std::vector<T>& values)
{
    put(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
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
putOffsets(const Put& put, const std::uint64_t (&counts)[3])
{
    std::uint64_t firstNode[3] = {0, 8 * counts[0], 8 * counts[0] + 4 * counts[1]};
    std::vector<Offset> block;
    forEachCellBlock(counts, [&](int k, std::uint64_t e, std::uint64_t n) {
        block.resize(n);
        const std::uint64_t per = std::uint64_t(kCornersOfKind[k]);
        for (std::uint64_t i = 0; i < n; ++i) block[i] = Offset(firstNode[k] + (e + i + 1) * per);
        putValues(put, block);
    });
}

void
putPerCell(const Put& put, const std::uint64_t (&counts)[3], const std::uint8_t (&perKind)[3])
{
    std::vector<std::uint8_t> block;
    forEachCellBlock(counts, [&](int k, std::uint64_t, std::uint64_t n) {
        block.assign(n, perKind[k]);
        putValues(put, block);
    });
}

struct PartsArrays
{
    const SlabParts& parts;
    std::uint64_t counts[3];
    bool offsets32;

    std::uint64_t bytes(int array) const
    {
        const std::uint64_t cells = counts[0] + counts[1] + counts[2];
        switch (array) {
            case 0:
                return 24 * parts.nodeCount();
            case 1:
                return 4 * (8 * counts[0] + 4 * counts[1] + 5 * counts[2]);
            case 2:
                return (offsets32 ? 4 : 8) * cells;
            default:
                return cells;
        }
    }

    // The bytes of `array` in order, a part or a block at a time.
    void put(int array, const Put& put) const
    {
        switch (array) {
            case 0:
                parts.forEachNodes(
                    [&](std::uint64_t, const std::vector<double>& xyz) { putValues(put, xyz); });
                break;
            case 1:
                for (int k = 0; k < 3; ++k) {
                    parts.forEachElements(
                        k, [&](std::uint64_t, const std::vector<std::uint32_t>& ids) {
                            putValues(put, ids);
                        });
                }
                break;
            case 2:
                if (offsets32)
                    putOffsets<std::uint32_t>(put, counts);
                else
                    putOffsets<std::int64_t>(put, counts);
                break;
            case 3:
                putPerCell(put, counts, kVtkTypeOfKind);
                break;
            case 4:
                putPerCell(put, counts, kKindOfKind);
                break;
            default:
                for (int k = 0; k < 3; ++k)
                    parts.forEachCases(
                        k, [&](const std::vector<std::uint8_t>& c) { putValues(put, c); });
        }
    }
};

void
putRaw(
    TextOutput& out, VtuLayout& layout, const PartsArrays& arrays, const MeshFileOptions& options)
{
    for (int a = 0; a < kArrays; ++a) layout.arrayBytes.push_back(8 + arrays.bytes(a));
    out.put(vtuXml(layout, options));
    const Put put = [&](const char* data, std::uint64_t bytes) { out.put(data, bytes); };
    for (int a = 0; a < kArrays; ++a) {
        const std::uint64_t bytes = arrays.bytes(a);
        out.put(reinterpret_cast<const char*>(&bytes), sizeof bytes);
        arrays.put(a, put);
    }
}

void
putCompressed(
    TextOutput& out, VtuLayout& layout, const PartsArrays& arrays, const MeshFileOptions& options)
{
    SpillFile blocks(arrays.parts.spill.directory());
    std::vector<std::string> headers;
    std::vector<SpillFile::Span> bodies;
    for (int a = 0; a < kArrays; ++a) {
        const std::uint64_t start = blocks.size();
        ZlibBlockWriter writer(
            [&](const std::string& block) { blocks.write(block.data(), block.size()); });
        arrays.put(a, [&](const char* data, std::uint64_t bytes) { writer.append(data, bytes); });
        headers.push_back(writer.finish());
        bodies.push_back({start, blocks.size() - start});
        layout.arrayBytes.push_back(headers.back().size() + bodies.back().bytes);
    }
    out.put(vtuXml(layout, options));
    std::string copy;
    for (int a = 0; a < kArrays; ++a) {
        out.put(headers[std::size_t(a)]);
        const SpillFile::Span body = bodies[std::size_t(a)];
        for (std::uint64_t at = 0; at < body.bytes; at += kCopyBytes) {
            copy.resize(std::size_t(std::min(kCopyBytes, body.bytes - at)));
            blocks.read({body.offset + at, copy.size()}, copy.data());
            out.put(copy);
        }
    }
}

}  // namespace

void
writeVtuParts(const std::string& path, const SlabParts& parts, const MeshFileOptions& options)
{
    const ElementCounts e = parts.elementCounts();
    const PartsArrays arrays{parts, {e.hexes, e.tets, e.pyramids},
        8 * e.hexes + 4 * e.tets + 5 * e.pyramids <= std::numeric_limits<std::uint32_t>::max()};
    const std::uint64_t cells = e.hexes + e.tets + e.pyramids;
    writeMeshFile(path, parts.nodeCount(), cells, options, [&](TextOutput& out) {
        VtuLayout layout;
        layout.points = parts.nodeCount();
        layout.cells = cells;
        layout.offsets32 = arrays.offsets32;
        layout.compressed = options.compress;
        if (options.compress)
            putCompressed(out, layout, arrays, options);
        else
            putRaw(out, layout, arrays, options);
        out.put("\n  </AppendedData>\n</VTKFile>\n");
    });
}

}  // namespace vdbmesh::detail
