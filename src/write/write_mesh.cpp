// Writers. Coordinates go out as the shortest decimal that reads back to the same double
// (std::to_chars): at z = -800 mm a fixed 6-digit format would resolve only 1e-3 mm, about
// tau * h, and valid tets would go flat on disk. Output is built in large buffers and written
// with one stream; errors (a full disk) are checked after every flush.
#include "vdbmesh/write/write_mesh.h"

#include "vdbmesh/fe/quadratic_mesh.h"
#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/util/atomic_file.h"
#include "vdbmesh/util/errors.h"

#include "util/path_suffix.h"
#include "util/text_output.h"
#include "write/exchange_writers.h"
#include "write/inp_mesh_lines.h"
#include "write/inp_model_writer.h"
#include "write/vtu_compression.h"
#include "write/vtu_layout.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>

namespace vdbmesh {

namespace {

using detail::endsWith;
using detail::TextOutput;

// ---- ABAQUS / CalculiX ----------------------------------------------------------------------

// Every element: linear ones a block at a time (inp_mesh_lines.h); quadratic ones with their
// mid-edge nodes after the corners, the pyramid's collapsed top face's edges' mid-nodes being
// its apex too.
void
putAllElements(TextOutput& out, const VolumeMesh& mesh, bool calculix)
{
    if (!mesh.quadratic()) {
        detail::putLinearInpElements(out, wholeMeshBlocks(mesh), calculix);
        return;
    }
    using detail::InpNodeList;
    std::uint64_t firstId = 1;
    const auto putKind = [&](int kind, std::uint64_t count, auto nodesOf) {
        if (count == 0) return;
        detail::putInpElementHeader(out, kind, true, calculix);
        detail::putInpElementLines(out, firstId, count, nodesOf);
        firstId += count;
    };
    putKind(0, mesh.hexCount(), [&](std::uint64_t e, InpNodeList& n) {
        n.assign(&mesh.hexes[8 * e], &mesh.hexes[8 * e] + 8);
        n.insert(n.end(), &mesh.hexMidEdges[12 * e], &mesh.hexMidEdges[12 * e] + 12);
    });
    putKind(1, mesh.tetCount(), [&](std::uint64_t e, InpNodeList& n) {
        n.assign(&mesh.tets[4 * e], &mesh.tets[4 * e] + 4);
        n.insert(n.end(), &mesh.tetMidEdges[6 * e], &mesh.tetMidEdges[6 * e] + 6);
    });
    putKind(2, mesh.pyramidCount(), [&](std::uint64_t e, InpNodeList& n) {
        const std::uint32_t* p = &mesh.pyramids[5 * e];
        detail::linearInpNodes(2, p, true, n);  // the apex three times more, as C3D20R's corners
        const std::uint32_t* m = &mesh.pyramidMidEdges[8 * e];
        n.insert(n.end(), m, m + 4);                  // base edges
        n.insert(n.end(), {p[4], p[4], p[4], p[4]});  // the collapsed top face's edges
        n.insert(n.end(), m + 4, m + 8);              // edges to the apex
    });
}

// Quadratic hex-tet meshes: on a transition face the two tets' diagonal has a mid-edge node the
// hex does not have. Tying it to the hex face's serendipity field at the face centre,
// u = -1/4 (corners) + 1/2 (edge mid-nodes), closes the gap at that node (*EQUATION, three
// equations a face). A node the load case prescribes is left free of ties (a dependent node
// cannot also have a boundary condition).
void
putTransitionTies(TextOutput& out, const VolumeMesh& mesh, const FeModel* model)
{
    if (!mesh.quadratic() || mesh.tetCount() == 0 || mesh.hexCount() == 0) return;
    std::vector<std::uint8_t> prescribed(mesh.nodeCount(), 0);
    if (model) {
        for (auto v : model->inferiorNodes) prescribed[v] = 1;
        for (auto v : model->superiorNodes) prescribed[v] = 1;
    }
    auto hasEdge = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key =
            a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
        return std::binary_search(mesh.midEdgeKeys.begin(), mesh.midEdgeKeys.end(), key);
    };
    bool started = false;
    for (std::uint64_t h = 0; h < mesh.hexCount(); ++h) {
        for (int f = 1; f <= 6; ++f) {
            std::array<std::uint32_t, 4> c;
            faceCorners(mesh, h, f, c);
            for (int d = 0; d < 2; ++d) {
                if (!hasEdge(c[d], c[d + 2])) continue;
                const std::uint32_t m = midEdgeNode(mesh, c[d], c[d + 2]);
                if (prescribed[m]) continue;
                if (!started) {
                    out.put("** Transition faces: diagonal mid-nodes tied to the hex faces.\n");
                    started = true;
                }
                for (int dof = 1; dof <= 3; ++dof) {
                    const std::string k = ", " + std::to_string(dof) + ", ";
                    out.put("*EQUATION\n9\n");
                    out.putUnsigned(std::uint64_t(m) + 1);
                    out.put(k + "1.");
                    for (int i = 0; i < 4; ++i) {
                        out.put(i == 3 ? ",\n" : ", ");
                        out.putUnsigned(std::uint64_t(c[i]) + 1);
                        out.put(k + "0.25");
                    }
                    for (int i = 0; i < 4; ++i) {
                        out.put(i == 3 ? ",\n" : ", ");
                        out.putUnsigned(std::uint64_t(midEdgeNode(mesh, c[i], c[(i + 1) % 4])) + 1);
                        out.put(k + "-0.5");
                    }
                    out.put('\n');
                }
            }
        }
    }
}

// Every node on the boundary: the edge nodes and, in a quadratic mesh, the mid-edge nodes of
// the boundary faces' edges.
void
putSurfaceSet(TextOutput& out, const VolumeMesh& mesh, const FeModel* model)
{
    if (!mesh.edgeNodes) return;
    if (!mesh.quadratic() || !model) {
        detail::putSurfaceNodeRange(out, mesh.cornerNodes, mesh.edgeNodes);
        return;
    }
    std::vector<std::uint32_t> nodes;
    for (std::uint64_t v = mesh.cornerNodes; v < mesh.cornerNodes + mesh.edgeNodes; ++v)
        nodes.push_back(std::uint32_t(v));
    std::array<std::uint32_t, 4> corners;
    for (const auto& f : model->boundaryFaces) {
        const int n = faceCorners(mesh, f.element, f.face, corners);
        for (int i = 0; i < n; ++i)
            nodes.push_back(midEdgeNode(mesh, corners[i], corners[(i + 1) % n]));
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    out.put("*NSET, NSET=SURFACE\n");
    detail::putIdList(out, nodes, [](std::uint32_t v) { return v; });
}

void
writeInp(TextOutput& out, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    detail::putInpHeading(out, options);
    detail::putInpNodes(out, wholeMeshBlocks(mesh));
    putAllElements(out, mesh, options.dialect == InpDialect::CALCULIX);
    detail::putAllElementSet(out, {mesh.hexCount(), mesh.tetCount(), mesh.pyramidCount()});
    // One element set per label, ascending, 16 ids a line (ABAQUS's limit for data lines).
    if (!mesh.elementLabel.empty()) {
        std::vector<std::int32_t> labels = mesh.elementLabel;
        std::sort(labels.begin(), labels.end());
        labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
        for (const std::int32_t label : labels) {
            out.put("*ELSET, ELSET=" + labelSetName(label, options.labelSetNames) + "\n");
            std::vector<std::uint32_t> members;
            for (std::size_t e = 0; e < mesh.elementLabel.size(); ++e) {
                if (mesh.elementLabel[e] == label) members.push_back(std::uint32_t(e));
            }
            detail::putIdList(out, members, [](std::uint32_t v) { return v; });
        }
    }
    putSurfaceSet(out, mesh, options.model);
    putTransitionTies(out, mesh, options.model);
    if (options.model) detail::writeFeModel(out, mesh, *options.model, options.dialect);
}

// ---- VTK XML ----------------------------------------------------------------------------------

using detail::VTK_HEXAHEDRON;
using detail::VTK_PYRAMID;
using detail::VTK_QUADRATIC_HEXAHEDRON;
using detail::VTK_QUADRATIC_PYRAMID;
using detail::VTK_QUADRATIC_TETRA;
using detail::VTK_TETRA;

std::string
xmlEscape(const std::string& s)
{
    std::string r;
    for (char c : s) {
        if (c == '<')
            r += "&lt;";
        else if (c == '>')
            r += "&gt;";
        else if (c == '&')
            r += "&amp;";
        else if (c == '-' && !r.empty() && r.back() == '-')
            r += " -";  // no "--" in a comment
        else
            r += c;
    }
    return r;
}

// One appended array: raw (a UInt64 byte count, then the bytes) or zlib blocks. A raw array
// may be written from several pieces (the mesh's hex, tet and pyramid arrays), so that the
// mesh's connectivity goes to the file without a copy.
struct AppendedArray
{
    template<typename T>
    AppendedArray(const std::vector<T>& values, bool compress)
        : AppendedArray(
              {{reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)}}, compress)
    {}
    AppendedArray(std::vector<std::pair<const char*, std::uint64_t>> parts, bool compress)
        : pieces(std::move(parts)), compressed(compress)
    {
        for (const auto& [data, size] : pieces) bytes += size;
        if (!compressed) return;
        // zlib blocks run across the pieces: the writer takes them in turn, without a copy.
        std::string blocks;
        detail::ZlibBlockWriter writer([&](const std::string& block) { blocks += block; });
        for (const auto& [data, size] : pieces) writer.append(data, size);
        packed = writer.finish() + blocks;
    }
    std::uint64_t size() const
    {
        return compressed ? packed.size() : sizeof(std::uint64_t) + bytes;
    }
    void write(TextOutput& out) const
    {
        if (compressed) {
            out.put(packed.data(), packed.size());
            return;
        }
        out.put(reinterpret_cast<const char*>(&bytes), sizeof bytes);
        for (const auto& [data, size] : pieces) out.put(data, size);
    }

    std::vector<std::pair<const char*, std::uint64_t>> pieces;
    std::uint64_t bytes = 0;
    bool compressed;
    std::string packed;
};

template<typename T>
std::pair<const char*, std::uint64_t>
piece(const std::vector<T>& values)
{
    return {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)};
}

}  // namespace

namespace detail {

std::string
vtuXml(const VtuLayout& layout, const MeshFileOptions& options)
{
    std::vector<std::string> at;
    std::uint64_t offset = 0;
    for (const std::uint64_t bytes : layout.arrayBytes) {
        at.push_back(std::to_string(offset));
        offset += bytes;
    }
    const std::string &pointsAt = at[0], &connectivityAt = at[1], &offsetsAt = at[2],
                      &typesAt = at[3], &kindsAt = at[4], &casesAt = at[5];
    const std::string labelsAt = layout.labelled ? at[6] : std::string();
    std::string xml = "<?xml version=\"1.0\"?>\n<!--";
    for (const auto& line : options.heading) xml += " " + xmlEscape(line) + " |";
    xml += " -->\n";
    xml += std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                       "byte_order=\"LittleEndian\" header_type=\"UInt64\"") +
        (layout.compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") +
        ">\n"
        "  <UnstructuredGrid>\n"
        "    <Piece NumberOfPoints=\"" +
        std::to_string(layout.points) + "\" NumberOfCells=\"" + std::to_string(layout.cells) +
        "\">\n"
        "      <Points>\n"
        "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
        "offset=\"" +
        pointsAt +
        "\"/>\n"
        "      </Points>\n"
        "      <Cells>\n"
        "        <DataArray type=\"UInt32\" Name=\"connectivity\" format=\"appended\" offset=\"" +
        connectivityAt +
        "\"/>\n"
        "        <DataArray type=\"" +
        (layout.offsets32 ? "UInt32" : "Int64") +
        "\" Name=\"offsets\" format=\"appended\" offset=\"" + offsetsAt +
        "\"/>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" +
        typesAt +
        "\"/>\n"
        "      </Cells>\n"
        "      <CellData Scalars=\"kind\">\n"
        "        <DataArray type=\"UInt8\" Name=\"kind\" format=\"appended\" offset=\"" +
        kindsAt +
        "\"/>\n"
        "        <DataArray type=\"UInt8\" Name=\"case\" format=\"appended\" offset=\"" +
        casesAt + "\"/>\n" +
        (layout.labelled
                ? "        <DataArray type=\"Int32\" Name=\"label\" format=\"appended\" offset=\"" +
                    labelsAt + "\"/>\n"
                : "") +
        "      </CellData>\n"
        "    </Piece>\n"
        "  </UnstructuredGrid>\n"
        "  <AppendedData encoding=\"raw\">\n   _";
    return xml;
}

}  // namespace detail

namespace {

void
writeVtu(TextOutput& out, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    // The cell arrays, filled in parallel: every element's slots follow from its index.
    const std::uint64_t cells = mesh.elementCount();
    const bool q = mesh.quadratic();
    struct Kind
    {
        const std::vector<std::uint32_t>* corners;
        int perCorner;
        const std::vector<std::uint32_t>* mids;
        int perMid;
        std::uint8_t vtkType, kind;
    };
    const Kind kindsOf[3] = {
        {&mesh.hexes, 8, &mesh.hexMidEdges, q ? 12 : 0,
            q ? VTK_QUADRATIC_HEXAHEDRON : VTK_HEXAHEDRON, 0},
        {&mesh.tets, 4, &mesh.tetMidEdges, q ? 6 : 0, q ? VTK_QUADRATIC_TETRA : VTK_TETRA, 1},
        {&mesh.pyramids, 5, &mesh.pyramidMidEdges, q ? 8 : 0,
            q ? VTK_QUADRATIC_PYRAMID : VTK_PYRAMID, 2},
    };
    std::uint64_t firstCell[4] = {0}, firstNode[4] = {0};
    for (int k = 0; k < 3; ++k) {
        const std::uint64_t count = kindsOf[k].corners->size() / std::size_t(kindsOf[k].perCorner);
        firstCell[k + 1] = firstCell[k] + count;
        firstNode[k + 1] =
            firstNode[k] + count * std::uint64_t(kindsOf[k].perCorner + kindsOf[k].perMid);
    }
    // Node ids are below 2^31 (the mesher's limit), so UInt32 holds them. A linear mesh's
    // connectivity is the mesh's own hex, tet and pyramid arrays one after another; only
    // quadratic cells, whose mid-edge nodes VTK lists after the corners, need a copy.
    // Offsets fit UInt32 unless the mesh has more than 2^32 connectivity entries.
    const bool offsets32 = firstNode[3] <= std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> quadraticConnectivity(q ? firstNode[3] : 0),
        offsets32Values(offsets32 ? cells : 0);
    std::vector<std::int64_t> offsets64Values(offsets32 ? 0 : cells);
    std::vector<std::uint8_t> types(cells), kinds(cells);
    for (int k = 0; k < 3; ++k) {
        const Kind& K = kindsOf[k];
        const std::uint64_t per = std::uint64_t(K.perCorner + K.perMid);
        tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, firstCell[k + 1] - firstCell[k]),
            [&](const tbb::blocked_range<std::uint64_t>& r) {
                for (std::uint64_t e = r.begin(); e < r.end(); ++e) {
                    if (q) {
                        std::uint32_t* c = &quadraticConnectivity[firstNode[k] + e * per];
                        for (int i = 0; i < K.perCorner; ++i)
                            *c++ = (*K.corners)[e * std::uint64_t(K.perCorner) + std::uint64_t(i)];
                        for (int i = 0; i < K.perMid; ++i)
                            *c++ = (*K.mids)[e * std::uint64_t(K.perMid) + std::uint64_t(i)];
                    }
                    const std::uint64_t cell = firstCell[k] + e;
                    const std::uint64_t end = firstNode[k] + (e + 1) * per;
                    if (offsets32)
                        offsets32Values[cell] = std::uint32_t(end);
                    else
                        offsets64Values[cell] = std::int64_t(end);
                    types[cell] = K.vtkType;
                    kinds[cell] = K.kind;
                }
            });
    }

    // Offsets in the order the blocks are written.
    const bool labelled = !mesh.elementLabel.empty();
    std::vector<AppendedArray> arrays;
    arrays.reserve(7);
    arrays.emplace_back(mesh.nodes, options.compress);
    if (q)
        arrays.emplace_back(quadraticConnectivity, options.compress);
    else
        arrays.emplace_back(std::vector{piece(mesh.hexes), piece(mesh.tets), piece(mesh.pyramids)},
            options.compress);
    if (offsets32)
        arrays.emplace_back(offsets32Values, options.compress);
    else
        arrays.emplace_back(offsets64Values, options.compress);
    arrays.emplace_back(types, options.compress);
    arrays.emplace_back(kinds, options.compress);
    arrays.emplace_back(
        std::vector{piece(mesh.hexCase), piece(mesh.tetCase), piece(mesh.pyramidCase)},
        options.compress);
    if (labelled) arrays.emplace_back(mesh.elementLabel, options.compress);
    detail::VtuLayout layout;
    layout.points = mesh.nodeCount();
    layout.cells = cells;
    layout.offsets32 = offsets32;
    layout.compressed = options.compress;
    layout.labelled = labelled;
    for (const auto& a : arrays) layout.arrayBytes.push_back(a.size());
    out.put(detail::vtuXml(layout, options));
    for (const auto& a : arrays) a.write(out);
    out.put("\n  </AppendedData>\n</VTKFile>\n");
}

// Replaces the heading's placeholders in the written file, in order, by the late text's parts:
// the first occurrences are the heading's, since the heading comes before any mesh data and
// nothing before it holds NULs.
void
putLateText(const std::string& written, const std::string& shown, const MeshFileOptions& options)
{
    if (!takesLateText(shown)) throw std::logic_error("writeMesh: late text is for .inp and .vtu");
    std::size_t headingBytes = 4096;
    for (const auto& line : options.heading) headingBytes += line.size();
    std::fstream file(written, std::ios::binary | std::ios::in | std::ios::out);
    std::string head(headingBytes, '\0');
    file.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(file.gcount()));
    file.clear();
    const std::string text = options.lateText();
    const std::size_t width = kLateTextPlaceholder.size();
    if (text.empty() || text.size() % width != 0)
        throw std::logic_error("writeMesh: late text of the wrong length");
    std::size_t at = 0;
    for (std::size_t part = 0; part < text.size(); part += width, at += width) {
        at = head.find(kLateTextPlaceholder, at);
        if (at == std::string::npos)
            throw std::logic_error("writeMesh: late text without its placeholder in the heading");
        file.seekp(std::streamoff(at));
        file.write(text.data() + part, std::streamsize(width));
    }
    file.close();
    if (!file) throw OutputError(shown + ": write failed (disk full?)");
}

}  // namespace

bool
takesLateText(const std::string& path)
{
    return endsWith(path, ".inp") || endsWith(path, ".vtu");
}

IdLimit
outputIdLimit(const std::string& path, InpDialect dialect)
{
    if (endsWith(path, ".inp") && dialect == InpDialect::ABAQUS)
        return {999999999, path + " (ABAQUS numbers nodes and elements up to 999 999 999)"};
    return {};
}

bool
isMeshFileExtension(const std::string& path)
{
    for (const char* ext : {".inp", ".vtu", ".msh", ".stl", ".ply"}) {
        if (endsWith(path, ext)) return true;
    }
    return false;
}

namespace detail {

void
writeMeshFile(const std::string& path, std::uint64_t nodes, std::uint64_t elements,
    const MeshFileOptions& options, const std::function<void(TextOutput&)>& write)
{
    if (!isMeshFileExtension(path)) {
        throw UsageError(path + ": unknown mesh format (" + kMeshFormatsHint + ")");
    }
    requireIdsWithin(nodes, elements, outputIdLimit(path, options.dialect));
    AtomicFile file(path);
    TextOutput out(file.temporaryPath(), path);
    write(out);
    out.close();
    if (options.lateText) putLateText(file.temporaryPath(), path, options);
    file.commit();
}

}  // namespace detail

namespace {

void
writeFormat(TextOutput& out, const std::string& path, const VolumeMesh& mesh,
    const MeshFileOptions& options)
{
    if (endsWith(path, ".inp")) {
        writeInp(out, mesh, options);
    } else if (endsWith(path, ".vtu")) {
        writeVtu(out, mesh, options);
    } else if (endsWith(path, ".msh")) {
        detail::writeGmsh(out, wholeMeshBlocks(mesh), &mesh, options);
    } else if (endsWith(path, ".stl")) {
        detail::writeStl(out, mesh, boundaryFaces(mesh), options);
    } else {
        detail::writePly(out, mesh, boundaryFaces(mesh), options);
    }
}

}  // namespace

void
writeMesh(const std::string& path, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    detail::writeMeshFile(path, mesh.nodeCount(), mesh.elementCount(), options,
        [&](TextOutput& out) { writeFormat(out, path, mesh, options); });
}

InpDialect
parseInpDialect(const std::string& name)
{
    if (name == "abaqus") return InpDialect::ABAQUS;
    if (name == "calculix") return InpDialect::CALCULIX;
    throw UsageError("unknown dialect '" + name + "' (expected abaqus or calculix)");
}

const char*
inpDialectName(InpDialect dialect)
{
    return dialect == InpDialect::ABAQUS ? "abaqus" : "calculix";
}

}  // namespace vdbmesh
