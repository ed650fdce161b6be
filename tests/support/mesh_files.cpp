#include "support/mesh_files.h"

#include "vdbmesh/util/whole_file.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace vdbmesh::test {

std::string
readBytes(const std::string& path)
{
    return readWholeFile(path);
}

namespace {

std::string
upper(std::string s)
{
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// The comma-separated fields of a line, trimmed, as views into it: the reader splits every
// line of decks with millions of them, and a string per field was most of its time.
void
splitCommas(std::string_view line, std::vector<std::string_view>& out)
{
    out.clear();
    if (line.empty()) return;
    for (std::size_t from = 0;;) {
        const std::size_t comma = std::min(line.find(',', from), line.size());
        std::string_view item = line.substr(from, comma - from);
        const auto b = item.find_first_not_of(" \t\r");
        const auto e = item.find_last_not_of(" \t\r");
        out.push_back(b == std::string_view::npos ? std::string_view() : item.substr(b, e - b + 1));
        if (comma == line.size()) break;
        from = comma + 1;
    }
    // std::getline's fields: a trailing comma ends the last one, it does not open another.
    if (!line.empty() && line.back() == ',') out.pop_back();
}

// A whole field as a number (long or double), or an error naming it: what std::stol and
// std::stod read from vdbmesh's fields, without their copies.
template<typename Number>
Number
toNumber(std::string_view field, const std::string& path)
{
    Number v = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (ec != std::errc() || end != field.data() + field.size()) {
        throw std::runtime_error(path + ": not a number: '" + std::string(field) + "'");
    }
    return v;
}

long
toLong(std::string_view field, const std::string& path)
{
    return toNumber<long>(field, path);
}

double
toDouble(std::string_view field, const std::string& path)
{
    return toNumber<double>(field, path);
}

}  // namespace

ParsedMesh
readInp(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    ParsedMesh out;
    std::vector<long> nodeIds;
    std::string line, section, type, elset;
    bool generate = false;
    struct FileElement
    {
        std::array<long, 8> nodes;  // node ids as in the file
        int count = 0;
        ElementKind kind = ElementKind::TET;
    };
    std::vector<FileElement> elements;
    std::vector<long> surfaceIds;
    std::vector<std::string_view> f;
    while (std::getline(in, line)) {
        if (line.rfind("**", 0) == 0) continue;
        if (!line.empty() && line[0] == '*') {
            const std::string key = upper(line);
            section = key.substr(0, key.find(','));
            section.erase(section.find_last_not_of(" \t\r") + 1);
            type.clear();
            generate = key.find("GENERATE") != std::string::npos;
            if (section == "*ELEMENT") {
                const auto at = key.find("TYPE=");
                type = key.substr(at + 5, key.find_first_of(", ", at + 5) - at - 5);
            }
            if (section == "*NSET" && key.find("NSET=SURFACE") == std::string::npos)
                section = "*OTHERNSET";
            if (section == "*ELSET") {
                const auto at = key.find("ELSET=");
                elset = key.substr(at + 6, key.find_first_of(", ", at + 6) - at - 6);
            }
            continue;
        }
        if (section == "*HEADING") {
            out.heading.push_back(line);
        } else if (section == "*NODE") {
            splitCommas(line, f);
            nodeIds.push_back(toLong(f.at(0), path));
            out.mesh.nodes.push_back(
                {toDouble(f.at(1), path), toDouble(f.at(2), path), toDouble(f.at(3), path)});
        } else if (section == "*ELEMENT") {
            splitCommas(line, f);
            toLong(f.at(0), path);  // the element's id: a number, not otherwise used
            FileElement e;
            for (std::size_t i = 1; i < f.size(); ++i) {
                if (f[i].empty()) continue;
                if (e.count == 8)
                    throw std::runtime_error(path + ": more than 8 nodes in an element");
                e.nodes[std::size_t(e.count++)] = toLong(f[i], path);
            }
            const auto& n = e.nodes;
            if (type == "C3D8") {
                if (e.count != 8) throw std::runtime_error(path + ": a C3D8 without 8 nodes");
                e.kind = n[4] == n[5] && n[5] == n[6] && n[6] == n[7] ? ElementKind::PYRAMID
                                                                      : ElementKind::HEX;
                if (e.kind == ElementKind::PYRAMID) e.count = 5;
            } else if (type == "C3D5") {
                e.kind = ElementKind::PYRAMID;
            } else if (type != "C3D4") {
                throw std::runtime_error(path + ": unexpected element type " + type);
            }
            elements.push_back(e);
        } else if (section == "*ELSET") {
            splitCommas(line, f);
            for (const auto item : f) {
                if (item.empty()) continue;
                if (!std::isdigit(static_cast<unsigned char>(item[0]))) break;  // a set of sets
                out.elementSets[elset].push_back(int(toLong(item, path) - 1));
            }
        } else if (section == "*NSET") {
            splitCommas(line, f);
            if (generate) {
                const long step = f.size() > 2 ? toLong(f[2], path) : 1;
                const long last = toLong(f.at(1), path);
                for (long id = toLong(f.at(0), path); id <= last; id += step)
                    surfaceIds.push_back(id);
            } else {
                for (const auto field : f) {
                    if (!field.empty()) surfaceIds.push_back(toLong(field, path));
                }
            }
        }
    }
    // vdbmesh numbers nodes 1..N in order; insist on it rather than remapping.
    for (std::size_t i = 0; i < nodeIds.size(); ++i) {
        if (nodeIds[i] != long(i) + 1)
            throw std::runtime_error(path + ": node ids are not 1..N in order");
    }
    out.mesh.elements.reserve(elements.size());
    for (const FileElement& e : elements) {
        CheckElement el;
        el.kind = e.kind;
        for (std::size_t i = 0; i < std::size_t(e.count); ++i) {
            const long n = e.nodes[i];
            if (n < 1 || n > long(nodeIds.size()))
                throw std::runtime_error(path + ": element references a missing node");
            el.nodes[i] = int(n - 1);
        }
        out.mesh.elements.push_back(el);
        out.hexes += el.kind == ElementKind::HEX;
        out.tets += el.kind == ElementKind::TET;
        out.pyramids += el.kind == ElementKind::PYRAMID;
    }
    out.mesh.surfaceNode.assign(out.mesh.nodes.size(), false);
    for (long id : surfaceIds) {
        out.surfaceNodes.push_back(int(id - 1));
        out.mesh.surfaceNode[std::size_t(id - 1)] = true;
    }
    if (surfaceIds.empty()) out.mesh.surfaceNode.clear();
    return out;
}

ParsedMesh
readVtu(const std::string& path)
{
    const std::string bytes = readBytes(path);
    auto attr = [&](std::size_t from, const std::string& name) {
        const auto at = bytes.find(name + "=\"", from);
        if (at == std::string::npos) throw std::runtime_error(path + ": no " + name);
        const auto b = at + name.size() + 2;
        return bytes.substr(b, bytes.find('"', b) - b);
    };
    const std::size_t piece = bytes.find("<Piece");
    const long points = std::stol(attr(piece, "NumberOfPoints"));
    const long cells = std::stol(attr(piece, "NumberOfCells"));
    const std::size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
    auto block = [&](const std::string& marker) {
        const auto at = bytes.find(marker);
        if (at == std::string::npos) throw std::runtime_error(path + ": no " + marker);
        const std::size_t offset = std::stoul(attr(at, "offset"));
        std::uint64_t size = 0;
        std::memcpy(&size, bytes.data() + data + offset, 8);
        return std::string(bytes.data() + data + offset + 8, size);
    };
    const std::string pts = block("NumberOfComponents=\"3\"");
    const std::string conn = block("Name=\"connectivity\"");
    const std::string offs = block("Name=\"offsets\"");
    // Integer arrays as their tag declares them (vdbmesh writes UInt32 where ids fit).
    auto integerReader = [&](const std::string& marker, const std::string& array) {
        const std::string type = attr(bytes.rfind("<DataArray", bytes.find(marker)), "type");
        if (type != "Int64" && type != "UInt32")
            throw std::runtime_error(path + ": " + marker + " has type " + type);
        const std::size_t width = type == "Int64" ? 8 : 4;
        return [&array, width](std::int64_t i) {
            if (width == 8) {
                std::int64_t v;
                std::memcpy(&v, array.data() + 8 * i, 8);
                return v;
            }
            std::uint32_t v;
            std::memcpy(&v, array.data() + 4 * i, 4);
            return std::int64_t(v);
        };
    };
    const auto connAt = integerReader("Name=\"connectivity\"", conn);
    const auto offsAt = integerReader("Name=\"offsets\"", offs);
    const std::string types = block("Name=\"types\"");
    if (pts.size() != std::size_t(points) * 24 || types.size() != std::size_t(cells)) {
        throw std::runtime_error(path + ": array sizes do not match the counts");
    }
    ParsedMesh out;
    out.mesh.nodes.reserve(std::size_t(points));
    out.mesh.elements.reserve(std::size_t(cells));
    for (long i = 0; i < points; ++i) {
        Vec3 p;
        std::memcpy(p.data(), pts.data() + 24 * i, 24);
        out.mesh.nodes.push_back(p);
    }
    std::int64_t begin = 0;
    for (long c = 0; c < cells; ++c) {
        const std::int64_t end = offsAt(c);
        CheckElement el;
        const int t = static_cast<unsigned char>(types[std::size_t(c)]);
        el.kind = t == 12 ? ElementKind::HEX : t == 10 ? ElementKind::TET : ElementKind::PYRAMID;
        if ((t != 10 && t != 12 && t != 14) || end - begin != el.nodeCount()) {
            throw std::runtime_error(path + ": unexpected cell");
        }
        for (int i = 0; i < el.nodeCount(); ++i) {
            el.nodes[i] = int(connAt(begin + i));
        }
        begin = end;
        out.mesh.elements.push_back(el);
        out.hexes += el.kind == ElementKind::HEX;
        out.tets += el.kind == ElementKind::TET;
        out.pyramids += el.kind == ElementKind::PYRAMID;
    }
    return out;
}

}  // namespace vdbmesh::test
