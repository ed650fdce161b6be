// Writers. Coordinates go out as the shortest decimal that reads back to the same double
// (std::to_chars): at z = -800 mm a fixed 6-digit format would resolve only 1e-3 mm, about
// tau * h, and valid tets would go flat on disk. Output is built in large buffers and written
// with one stream; errors (a full disk) are checked after every flush.
#include "vdbmesh/write_mesh.h"

#include "vdbmesh/atomic_file.h"
#include "vdbmesh/errors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vdbmesh {

namespace {

bool
endsWith(const std::string& s, const char* suffix)
{
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// A buffered writer over an ofstream that throws on the first failed write.
class Output
{
public:
    Output(const std::string& tmpPath, const std::string& shownPath)
        : mStream(tmpPath, std::ios::binary), mShown(shownPath)
    {
        if (!mStream) throw OutputError(mShown + ": cannot create file");
        mBuffer.reserve(kChunk + 4096);
    }
    void put(const char* s, std::size_t n)
    {
        mBuffer.append(s, n);
        if (mBuffer.size() >= kChunk) flush();
    }
    void put(const std::string& s) { put(s.data(), s.size()); }
    void put(char c) { mBuffer.push_back(c); }
    void putUnsigned(std::uint64_t v)
    {
        char b[24];
        const auto r = std::to_chars(b, b + sizeof b, v);
        put(b, std::size_t(r.ptr - b));
    }
    // The shortest decimal that reads back to the same double, except where that needs more
    // than 20 characters: CalculiX reads at most 20 per field. Only numbers below 1 in
    // magnitude can (fixed notation of larger ones never exceeds 19 characters); they get the
    // most significant digits that fit, 14 or 15 (a relative error below 1e-14).
    void putDouble(double v)
    {
        char b[32];
        auto r = std::to_chars(b, b + sizeof b, v);
        for (int precision = 16; r.ptr - b > 20 && precision > 0; --precision) {
            r = std::to_chars(b, b + sizeof b, v, std::chars_format::scientific, precision);
        }
        put(b, std::size_t(r.ptr - b));
    }
    void flush()
    {
        mStream.write(mBuffer.data(), std::streamsize(mBuffer.size()));
        mBuffer.clear();
        if (!mStream) throw OutputError(mShown + ": write failed (disk full?)");
    }
    void close()
    {
        flush();
        mStream.close();
        if (!mStream) throw OutputError(mShown + ": write failed when closing");
    }

private:
    static constexpr std::size_t kChunk = 1 << 22;
    std::ofstream mStream;
    std::string mShown;
    std::string mBuffer;
};

// ---- ABAQUS / CalculiX ----------------------------------------------------------------------

// 1-based ids, 16 a line (ABAQUS's limit for data lines).
template<typename Ids, typename Id>
void
putIdList(Output& out, const Ids& ids, Id toZeroBased)
{
    int onLine = 0;
    for (const auto& item : ids) {
        if (onLine) out.put(", ", 2);
        out.putUnsigned(std::uint64_t(toZeroBased(item)) + 1);
        if (++onLine == 16) {
            out.put('\n');
            onLine = 0;
        }
    }
    if (onLine) out.put('\n');
}

void
putFaces(Output& out, const char* name, const std::vector<ElementFace>& faces)
{
    if (faces.empty()) return;
    out.put(std::string("*SURFACE, NAME=") + name + ", TYPE=ELEMENT\n");
    for (const auto& f : faces) {
        out.putUnsigned(std::uint64_t(f.element) + 1);
        out.put(", S", 3);
        out.putUnsigned(f.face);
        out.put('\n');
    }
}

void
putNumber(Output& out, double v)
{
    out.putDouble(v);
}

void
putNode(Output& out, std::uint64_t id, const std::array<double, 3>& p)
{
    out.putUnsigned(id);
    for (double v : p) {
        out.put(", ", 2);
        out.putDouble(v);
    }
    out.put('\n');
}

// Rigid plates. ABAQUS: TIE NSET and the reference node's dofs 4-6 for rotation; CalculiX:
// NSET and an explicit ROT NODE whose dofs 1-3 are the rotations.
void
writePlates(Output& out, const FeModel& model, std::uint64_t nodeCount, InpDialect dialect, int dof, double value)
{
    const bool ccx = dialect == InpDialect::CALCULIX;
    const std::uint64_t refInf = nodeCount + 1, refSup = nodeCount + 2, rotInf = nodeCount + 3, rotSup = nodeCount + 4;
    out.put("** Rigid end plates: reference nodes at the end sets' centroids.\n*NODE, NSET=REF_INFERIOR\n");
    putNode(out, refInf, model.inferiorCentroid);
    out.put("*NODE, NSET=REF_SUPERIOR\n");
    putNode(out, refSup, model.superiorCentroid);
    if (ccx) {
        out.put("*NODE\n");
        putNode(out, rotInf, model.inferiorCentroid);
        putNode(out, rotSup, model.superiorCentroid);
    }
    const std::string tie = ccx ? "NSET=" : "TIE NSET=";
    out.put("*RIGID BODY, " + tie + "INFERIOR, REF NODE=" + std::to_string(refInf) +
            (ccx ? ", ROT NODE=" + std::to_string(rotInf) : std::string()) + "\n");
    out.put("*RIGID BODY, " + tie + "SUPERIOR, REF NODE=" + std::to_string(refSup) +
            (ccx ? ", ROT NODE=" + std::to_string(rotSup) : std::string()) + "\n");
    // Inferior plate fixed; superior plate free only along the axis.
    out.put("*BOUNDARY\n" + std::to_string(refInf) + ", 1, 3, 0.\n");
    out.put(ccx ? std::to_string(rotInf) + ", 1, 3, 0.\n" + std::to_string(rotSup) + ", 1, 3, 0.\n"
                : std::to_string(refInf) + ", 4, 6, 0.\n" + std::to_string(refSup) + ", 4, 6, 0.\n");
    for (int d = 1; d <= 3; ++d) {
        if (d != dof) out.put(std::to_string(refSup) + ", " + std::to_string(d) + ", " + std::to_string(d) + ", 0.\n");
    }
    out.put("*STEP\n*STATIC\n*BOUNDARY\n" + std::to_string(refSup) + ", " + std::to_string(dof) + ", " + std::to_string(dof) + ", ");
    out.putDouble(value);
    out.put("\n*NODE PRINT, NSET=REF_SUPERIOR, TOTALS=YES\nRF\n*NODE FILE\nU, RF\n*EL FILE\nS\n*END STEP\n");
}

void
writeFeModel(Output& out, const FeModel& model, std::uint64_t nodeCount, InpDialect dialect)
{
    if (!model.inferiorNodes.empty()) {
        out.put("*NSET, NSET=INFERIOR\n");
        putIdList(out, model.inferiorNodes, [](std::uint32_t v) { return v; });
    }
    if (!model.superiorNodes.empty()) {
        out.put("*NSET, NSET=SUPERIOR\n");
        putIdList(out, model.superiorNodes, [](std::uint32_t v) { return v; });
    }
    putFaces(out, "BOUNDARY", model.boundaryFaces);
    putFaces(out, "INFERIOR_FACES", model.inferiorFaces);
    putFaces(out, "SUPERIOR_FACES", model.superiorFaces);
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
        std::vector<std::uint32_t> members;
        for (std::size_t e = 0; e < model.elementMaterial.size(); ++e) {
            if (model.elementMaterial[e] == m) members.push_back(std::uint32_t(e));
        }
        if (members.empty()) continue;
        const auto& mat = model.materials[m];
        out.put("*ELSET, ELSET=" + mat.name + "_ELEMENTS\n");
        putIdList(out, members, [](std::uint32_t v) { return v; });
        out.put("*MATERIAL, NAME=" + mat.name + "\n*ELASTIC\n");
        putNumber(out, mat.youngsModulus);
        out.put(", ", 2);
        putNumber(out, mat.poissonRatio);
        out.put("\n*SOLID SECTION, ELSET=" + mat.name + "_ELEMENTS, MATERIAL=" + mat.name + "\n");
    }
    if (model.loadCase == LoadCase::COMPRESSION) {
        int dof = 0;
        double sign = 1;
        for (int a = 0; a < 3; ++a) {
            if (std::abs(model.axis[a]) > 0.5) {
                dof = a + 1;
                sign = model.axis[a] > 0 ? 1.0 : -1.0;
            }
        }
        if (model.plates) {
            writePlates(out, model, nodeCount, dialect, dof, -sign * model.displacement);
            return;
        }
        out.put("** Compression: INFERIOR fixed along the axis, pins against rigid-body motion,\n"
                "** SUPERIOR displaced towards INFERIOR.\n*BOUNDARY\nINFERIOR, " + std::to_string(dof) + ", " +
                std::to_string(dof) + ", 0.\n");
        for (const auto& [node, pinned] : model.rigidBodyPins) {
            out.putUnsigned(std::uint64_t(node) + 1);
            out.put(", " + std::to_string(pinned) + ", " + std::to_string(pinned) + ", 0.\n");
        }
        out.put("*STEP\n*STATIC\n*BOUNDARY\nSUPERIOR, " + std::to_string(dof) + ", " + std::to_string(dof) + ", ");
        putNumber(out, -sign * model.displacement);
        out.put("\n*NODE PRINT, NSET=SUPERIOR, TOTALS=YES\nRF\n*NODE FILE\nU, RF\n*EL FILE\nS\n*END STEP\n");
    }
}

void
putElements(Output& out, const char* type, const char* elset, const std::vector<std::uint32_t>& conn,
    int nodesPerElement, std::uint64_t& nextId, bool collapsePyramid)
{
    if (conn.empty()) return;
    out.put(std::string("*ELEMENT, TYPE=") + type + ", ELSET=" + elset + "\n");
    for (std::size_t e = 0; e < conn.size(); e += std::size_t(nodesPerElement)) {
        out.putUnsigned(nextId++);
        for (int i = 0; i < nodesPerElement; ++i) {
            out.put(", ", 2);
            out.putUnsigned(std::uint64_t(conn[e + i]) + 1);
        }
        if (collapsePyramid) {   // C3D8 with its top face collapsed onto the apex
            for (int i = 0; i < 3; ++i) {
                out.put(", ", 2);
                out.putUnsigned(std::uint64_t(conn[e + 4]) + 1);
            }
        }
        out.put('\n');
    }
}

void
writeInp(Output& out, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    out.put("*HEADING\n");
    for (const auto& line : options.heading) out.put(line + "\n");
    out.put("*NODE, NSET=NALL\n");
    for (std::uint64_t n = 0; n < mesh.nodeCount(); ++n) {
        out.putUnsigned(n + 1);
        for (int a = 0; a < 3; ++a) {
            out.put(", ", 2);
            out.putDouble(mesh.nodes[3 * n + a]);
        }
        out.put('\n');
    }
    std::uint64_t id = 1;
    putElements(out, "C3D8", "HEX", mesh.hexes, 8, id, false);
    putElements(out, "C3D4", "TET", mesh.tets, 4, id, false);
    const bool calculix = options.dialect == InpDialect::CALCULIX;
    putElements(out, calculix ? "C3D8" : "C3D5", "PYR", mesh.pyramids, 5, id, calculix);
    out.put("*ELSET, ELSET=ALL\n");
    std::string sets;
    for (auto [name, count] : {std::pair{"HEX", mesh.hexCount()}, {"TET", mesh.tetCount()}, {"PYR", mesh.pyramidCount()}}) {
        if (count) sets += std::string(sets.empty() ? "" : ", ") + name;
    }
    out.put(sets + "\n");
    // One element set per label, ascending, 16 ids a line (ABAQUS's limit for data lines).
    if (!mesh.elementLabel.empty()) {
        std::vector<std::int32_t> labels = mesh.elementLabel;
        std::sort(labels.begin(), labels.end());
        labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
        for (const std::int32_t label : labels) {
            const auto named = options.labelSetNames.find(label);
            out.put("*ELSET, ELSET=" + (named != options.labelSetNames.end() ? named->second : "LABEL_" + std::to_string(label)) + "\n");
            std::vector<std::uint32_t> members;
            for (std::size_t e = 0; e < mesh.elementLabel.size(); ++e) {
                if (mesh.elementLabel[e] == label) members.push_back(std::uint32_t(e));
            }
            putIdList(out, members, [](std::uint32_t v) { return v; });
        }
    }
    if (mesh.edgeNodes) {
        // Every edge node lies on the marching-cubes boundary; they are numbered contiguously.
        out.put("*NSET, NSET=SURFACE, GENERATE\n");
        out.putUnsigned(mesh.cornerNodes + 1);
        out.put(", ", 2);
        out.putUnsigned(mesh.cornerNodes + mesh.edgeNodes);
        out.put(", 1\n");
    }
    if (options.model) writeFeModel(out, *options.model, mesh.nodeCount(), options.dialect);
}

// ---- VTK XML ----------------------------------------------------------------------------------

enum : std::uint8_t { VTK_TETRA = 10, VTK_HEXAHEDRON = 12, VTK_PYRAMID = 14 };

std::string
xmlEscape(const std::string& s)
{
    std::string r;
    for (char c : s) {
        if (c == '<') r += "&lt;";
        else if (c == '>') r += "&gt;";
        else if (c == '&') r += "&amp;";
        else if (c == '-' && !r.empty() && r.back() == '-') r += " -";   // no "--" in a comment
        else r += c;
    }
    return r;
}

template<typename T>
void
putBlock(Output& out, const std::vector<T>& data)
{
    const std::uint64_t bytes = data.size() * sizeof(T);
    out.put(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    out.put(reinterpret_cast<const char*>(data.data()), bytes);
}

void
writeVtu(Output& out, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    const std::uint64_t cells = mesh.elementCount();
    std::vector<std::int64_t> connectivity;
    connectivity.reserve(mesh.hexes.size() + mesh.tets.size() + mesh.pyramids.size());
    for (auto v : mesh.hexes) connectivity.push_back(v);
    for (auto v : mesh.tets) connectivity.push_back(v);
    for (auto v : mesh.pyramids) connectivity.push_back(v);
    std::vector<std::int64_t> offsets;
    std::vector<std::uint8_t> types, kinds, cases;
    offsets.reserve(cells);
    std::int64_t end = 0;
    auto addCells = [&](std::uint64_t count, int nodes, std::uint8_t type, std::uint8_t kind,
                        const std::vector<std::uint8_t>& caseOf) {
        for (std::uint64_t i = 0; i < count; ++i) {
            end += nodes;
            offsets.push_back(end);
            types.push_back(type);
            kinds.push_back(kind);
        }
        cases.insert(cases.end(), caseOf.begin(), caseOf.end());
    };
    addCells(mesh.hexCount(), 8, VTK_HEXAHEDRON, 0, mesh.hexCase);
    addCells(mesh.tetCount(), 4, VTK_TETRA, 1, mesh.tetCase);
    addCells(mesh.pyramidCount(), 5, VTK_PYRAMID, 2, mesh.pyramidCase);

    std::uint64_t offset = 0;
    auto next = [&](std::uint64_t bytes) {
        const std::uint64_t at = offset;
        offset += sizeof(std::uint64_t) + bytes;
        return std::to_string(at);
    };
    // Offsets in the order the blocks are written (computed apart: the operands of one long
    // string expression have no defined evaluation order).
    const std::string pointsAt = next(mesh.nodes.size() * 8);
    const std::string connectivityAt = next(connectivity.size() * 8);
    const std::string offsetsAt = next(offsets.size() * 8);
    const std::string typesAt = next(types.size());
    const std::string kindsAt = next(kinds.size());
    const std::string casesAt = next(cases.size());
    const bool labelled = !mesh.elementLabel.empty();
    const std::string labelsAt = labelled ? next(mesh.elementLabel.size() * 4) : std::string();
    std::string xml = "<?xml version=\"1.0\"?>\n<!--";
    for (const auto& line : options.heading) xml += " " + xmlEscape(line) + " |";
    xml += " -->\n";
    xml += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
           "  <UnstructuredGrid>\n"
           "    <Piece NumberOfPoints=\"" + std::to_string(mesh.nodeCount()) + "\" NumberOfCells=\"" + std::to_string(cells) + "\">\n"
           "      <Points>\n"
           "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" + pointsAt + "\"/>\n"
           "      </Points>\n"
           "      <Cells>\n"
           "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" + connectivityAt + "\"/>\n"
           "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" + offsetsAt + "\"/>\n"
           "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" + typesAt + "\"/>\n"
           "      </Cells>\n"
           "      <CellData Scalars=\"kind\">\n"
           "        <DataArray type=\"UInt8\" Name=\"kind\" format=\"appended\" offset=\"" + kindsAt + "\"/>\n"
           "        <DataArray type=\"UInt8\" Name=\"case\" format=\"appended\" offset=\"" + casesAt + "\"/>\n" +
           (labelled ? "        <DataArray type=\"Int32\" Name=\"label\" format=\"appended\" offset=\"" + labelsAt + "\"/>\n" : "") +
           "      </CellData>\n"
           "    </Piece>\n"
           "  </UnstructuredGrid>\n"
           "  <AppendedData encoding=\"raw\">\n   _";
    out.put(xml);
    putBlock(out, mesh.nodes);
    putBlock(out, connectivity);
    putBlock(out, offsets);
    putBlock(out, types);
    putBlock(out, kinds);
    putBlock(out, cases);
    if (labelled) putBlock(out, mesh.elementLabel);
    out.put("\n  </AppendedData>\n</VTKFile>\n");
}

}  // namespace

bool
isMeshFileExtension(const std::string& path)
{
    return endsWith(path, ".inp") || endsWith(path, ".vtu");
}

void
writeMesh(const std::string& path, const VolumeMesh& mesh, const MeshFileOptions& options)
{
    if (!isMeshFileExtension(path)) {
        throw UsageError(path + ": unknown mesh format (use .inp or .vtu)");
    }
    AtomicFile file(path);
    Output out(file.temporaryPath(), path);
    if (endsWith(path, ".inp")) {
        writeInp(out, mesh, options);
    } else {
        writeVtu(out, mesh, options);
    }
    out.close();
    file.commit();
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
