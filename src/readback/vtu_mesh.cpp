#include "vdbmesh/readback/vtu_mesh.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/whole_file.h"

#include "write/vtu_compression.h"

#include <charconv>
#include <cstring>
#include <sstream>
#include <type_traits>

namespace vdbmesh {

namespace {

std::string
attribute(const std::string& tag, const std::string& name)
{
    const std::string key = " " + name + "=\"";
    const auto at = tag.find(key);
    if (at == std::string::npos) return "";
    const auto b = at + key.size();
    return tag.substr(b, tag.find('"', b) - b);
}

struct Array
{
    std::string type, format;
    std::uint64_t offset = 0;
    std::string ascii;
};

class VtuReader
{
public:
    VtuReader(std::string path) : mPath(std::move(path))
    {
        mText = readWholeFile(mPath);
        if (mText.find("<VTKFile") == std::string::npos ||
            attribute(mText.substr(mText.find("<VTKFile"), 400), "type") != "UnstructuredGrid") {
            throw InputError(mPath + ": not a VTK XML unstructured grid");
        }
        const std::string head = mText.substr(mText.find("<VTKFile"), 400);
        const std::string compressor = attribute(head, "compressor");
        if (compressor != "" && compressor != "vtkZLibDataCompressor") {
            throw InputError(mPath + ": " + compressor +
                " .vtu is not read; write it uncompressed or with zlib");
        }
        mZlib = compressor == "vtkZLibDataCompressor";
        mHeader64 = attribute(head, "header_type") == "UInt64";
        if (attribute(head, "byte_order") == "BigEndian")
            throw InputError(mPath + ": big-endian .vtu is not read");
        const auto appended = mText.find("<AppendedData");
        if (appended != std::string::npos) {
            const std::string tag = mText.substr(appended, mText.find('>', appended) - appended);
            if (attribute(tag, "encoding") != "raw")
                throw InputError(mPath + ": base64 appended data is not read; write raw");
            mData = mText.find('_', appended) + 1;
        }
    }

    Array find(const std::string& section, const std::string& name) const
    {
        const auto s = mText.find("<" + section);
        if (s == std::string::npos) throw InputError(mPath + ": no <" + section + "> section");
        auto at = mText.find("<DataArray", s);
        while (at != std::string::npos) {
            const std::string tag = mText.substr(at, mText.find('>', at) - at + 1);
            if (name.empty() || attribute(tag, "Name") == name) {
                Array a{attribute(tag, "type"), attribute(tag, "format"), 0, ""};
                if (a.format == "appended") {
                    const std::string offset = attribute(tag, "offset");
                    const auto r =
                        std::from_chars(offset.data(), offset.data() + offset.size(), a.offset);
                    if (r.ec != std::errc() || r.ptr != offset.data() + offset.size() ||
                        offset.empty()) {
                        throw InputError(
                            mPath + ": DataArray " + name + " has a bad offset '" + offset + "'");
                    }
                } else if (a.format == "ascii") {
                    const auto b = at + tag.size();
                    a.ascii = mText.substr(b, mText.find("</DataArray>", b) - b);
                } else {
                    throw InputError(mPath + ": " + a.format +
                        " data arrays are not read; write ascii or raw appended");
                }
                return a;
            }
            at = mText.find("<DataArray", at + 1);
        }
        throw InputError(mPath + ": no DataArray " + name + " in <" + section + ">");
    }

    // A stored value as T: floating values read as indices must fit (converting one that
    // does not is undefined behaviour; a fuzz finding); index checks come later.
    template<typename T, typename S>
    T convertValue(S v) const
    {
        if constexpr (std::is_integral_v<T> && std::is_floating_point_v<S>) {
            if (!(v >= -9.2e18 && v <= 9.2e18))
                throw InputError(mPath + ": an index or offset value is out of range");
        }
        return T(v);
    }

    template<typename T>
    std::vector<T> values(const Array& a) const
    {
        std::vector<T> out;
        if (a.format == "ascii") {
            std::istringstream s(a.ascii);
            double v;
            while (s >> v) out.push_back(convertValue<T>(v));
            return out;
        }
        const std::size_t headerSize = mHeader64 ? 8 : 4;
        if (mData == 0 || a.offset > mText.size() - mData ||
            mData + a.offset + headerSize > mText.size()) {
            throw InputError(mPath + ": appended data is truncated");
        }
        const std::size_t at = mData + a.offset;
        std::string inflated;
        const char* p = nullptr;
        std::uint64_t bytes = 0;
        if (mZlib) {
            inflated = detail::inflateZlibBlocks(
                &mText[at], mText.size() - at, int(headerSize), std::uint64_t(1) << 40, mPath);
            p = inflated.data();
            bytes = inflated.size();
        } else {
            if (mHeader64) {
                std::memcpy(&bytes, &mText[at], 8);
            } else {
                std::uint32_t b32 = 0;
                std::memcpy(&b32, &mText[at], 4);
                bytes = b32;
            }
            if (bytes > mText.size() - at - headerSize)
                throw InputError(mPath + ": appended data is truncated");
            p = &mText[at + headerSize];
        }
        auto convert = [&](auto sample) {
            using S = decltype(sample);
            const std::size_t n = bytes / sizeof(S);
            out.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                S v;
                std::memcpy(&v, p + i * sizeof(S), sizeof(S));
                out[i] = convertValue<T>(v);
            }
        };
        if (a.type == "Float64")
            convert(double());
        else if (a.type == "Float32")
            convert(float());
        else if (a.type == "Int64")
            convert(std::int64_t());
        else if (a.type == "UInt64")
            convert(std::uint64_t());
        else if (a.type == "Int32")
            convert(std::int32_t());
        else if (a.type == "UInt32")
            convert(std::uint32_t());
        else if (a.type == "UInt8")
            convert(std::uint8_t());
        else if (a.type == "Int8")
            convert(std::int8_t());
        else
            throw InputError(mPath + ": data type " + a.type + " is not read");
        return out;
    }

    const std::string& path() const { return mPath; }

private:
    std::string mPath, mText;
    bool mHeader64 = false, mZlib = false;
    std::size_t mData = 0;
};

}  // namespace

CornerMesh
readVtuCorners(const std::string& path, std::uint64_t* skipped)
{
    const VtuReader r(path);
    CornerMesh c;
    c.nodes = r.values<double>(r.find("Points", ""));
    const auto connectivity = r.values<std::int64_t>(r.find("Cells", "connectivity"));
    const auto offsets = r.values<std::int64_t>(r.find("Cells", "offsets"));
    const auto types = r.values<std::int64_t>(r.find("Cells", "types"));
    if (offsets.size() != types.size())
        throw InputError(path + ": offsets and types differ in length");
    const std::int64_t nodes = std::int64_t(c.nodes.size() / 3);
    std::int64_t begin = 0;
    std::uint64_t left = 0;
    for (std::size_t e = 0; e < types.size(); ++e) {
        const std::int64_t end = offsets[e];
        if (end < begin || end > std::int64_t(connectivity.size()))
            throw InputError(path + ": cell " + std::to_string(e) + " has bad offsets");
        int corners = 0;
        ElementShape shape = ElementShape::TET;
        const char* name = "";
        switch (types[e]) {
            case 10:
                corners = 4;
                shape = ElementShape::TET;
                name = "VTK_TETRA";
                break;
            case 24:
                corners = 4;
                shape = ElementShape::TET;
                name = "VTK_QUADRATIC_TETRA";
                break;
            case 14:
                corners = 5;
                shape = ElementShape::PYRAMID;
                name = "VTK_PYRAMID";
                break;
            case 27:
                corners = 5;
                shape = ElementShape::PYRAMID;
                name = "VTK_QUADRATIC_PYRAMID";
                break;
            case 12:
                corners = 8;
                shape = ElementShape::HEX;
                name = "VTK_HEXAHEDRON";
                break;
            case 25:
                corners = 8;
                shape = ElementShape::HEX;
                name = "VTK_QUADRATIC_HEXAHEDRON";
                break;
            default:
                ++left;
                begin = end;
                continue;
        }
        if (end - begin < corners)
            throw InputError(path + ": cell " + std::to_string(e) + " has too few nodes");
        std::array<std::uint32_t, 8> k{};
        for (int i = 0; i < corners; ++i) {
            const std::int64_t v = connectivity[std::size_t(begin + i)];
            if (v < 0 || v >= nodes)
                throw InputError(path + ": cell " + std::to_string(e) + " names point " +
                    std::to_string(v) + " of " + std::to_string(nodes));
            k[std::size_t(i)] = std::uint32_t(v);
        }
        c.add(shape, k, name);
        begin = end;
    }
    if (skipped) *skipped = left;
    return c;
}

}  // namespace vdbmesh
