#include "vdbmesh/readback/ccx_results.h"

#include "vdbmesh/util/errors.h"

#include "util/text_case.h"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace vdbmesh {

namespace {

using detail::upper;

// "... for set SUPERIOR and time  0.1000000E+01" -> "SUPERIOR".
std::string
setNameOf(const std::string& header)
{
    const auto at = header.find(" for set ");
    if (at == std::string::npos) return "";
    const auto b = at + 9, e = header.find(" and time", b);
    return upper(header.substr(b, e == std::string::npos ? std::string::npos : e - b));
}

bool
isValueLine(const std::string& line)
{
    for (char c : line) {
        if (c == ' ' || c == '\t') continue;
        return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
    }
    return false;
}

}  // namespace

CcxDat
readCcxDat(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the CalculiX printout");
    CcxDat dat;
    enum class Block { NONE, FORCES, STRESSES } block = Block::NONE;
    CcxNodeVectors* forces = nullptr;
    CcxPointStresses* stresses = nullptr;
    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.find(" forces (fx,fy,fz) for set ") != std::string::npos) {
            block = Block::FORCES;
            forces = &dat.forces[setNameOf(line)];
            *forces = CcxNodeVectors{};  // a later step replaces an earlier one
            continue;
        }
        if (line.find(" stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz) for set ") !=
            std::string::npos) {
            block = Block::STRESSES;
            stresses = &dat.stresses[setNameOf(line)];
            *stresses = CcxPointStresses{};
            continue;
        }
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (!isValueLine(line)) {
            block = Block::NONE;
            continue;
        }
        std::istringstream s(line);
        if (block == Block::FORCES) {
            std::uint64_t node = 0;
            double f[3];
            if (!(s >> node >> f[0] >> f[1] >> f[2]))
                throw InputError(path + ":" + std::to_string(lineNo) + ": malformed force line");
            forces->nodes.push_back(node);
            forces->values.insert(forces->values.end(), f, f + 3);
        } else if (block == Block::STRESSES) {
            std::uint64_t element = 0;
            int point = 0;
            double v[6];
            if (!(s >> element >> point >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5])) {
                throw InputError(path + ":" + std::to_string(lineNo) + ": malformed stress line");
            }
            stresses->elements.push_back(element);
            stresses->points.push_back(point);
            stresses->values.insert(stresses->values.end(), v, v + 6);
        }
    }
    return dat;
}

std::map<std::string, FrdField>
readFrdNodalResults(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the CalculiX results");
    std::map<std::string, FrdField> fields;
    FrdField current;
    bool inResults = false;
    std::string line;
    std::size_t lineNo = 0;
    auto fail = [&](const std::string& what) {
        throw InputError(path + ":" + std::to_string(lineNo) + ": " + what);
    };
    // Fixed columns: " -1", the node id in 10 characters, then values of 12 characters each.
    auto values = [&](const std::string& text, std::size_t from) {
        for (std::size_t at = from; at + 1 < text.size(); at += 12) {
            const std::string field = text.substr(at, 12);
            if (field.find_first_not_of(" \r") == std::string::npos) break;
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (end == field.c_str()) fail("malformed value '" + field + "'");
            current.values.push_back(v);
        }
    };
    while (std::getline(in, line)) {
        ++lineNo;
        if (lineNo == 1 && line.rfind("    1C", 0) != 0)
            fail("not an ASCII .frd file (binary output is not read)");
        if (line.rfind("  100C", 0) == 0) {
            inResults = true;
            current = FrdField{};
            continue;
        }
        if (!inResults || line.size() < 3) continue;
        const std::string key = line.substr(0, 3);
        if (key == " -4") {
            std::istringstream s(line.substr(3));
            s >> current.name;
        } else if (key == " -5") {
            std::istringstream s(line.substr(3));
            std::string name;
            s >> name;
            if (name != "ALL") current.componentNames.push_back(name);
        } else if (key == " -1") {
            if (line.size() < 13) fail("short value line");
            current.nodes.push_back(std::strtoull(line.substr(3, 10).c_str(), nullptr, 10));
            values(line, 13);
        } else if (key == " -2") {
            values(line, 13);
        } else if (key == " -3") {
            inResults = false;
            if (current.nodes.empty()) continue;
            if (current.values.size() % current.nodes.size() != 0)
                fail(current.name + ": nodes have different numbers of values");
            current.components = int(current.values.size() / current.nodes.size());
            fields[current.name] = std::move(current);
            current = FrdField{};
        }
    }
    return fields;
}

}  // namespace vdbmesh
