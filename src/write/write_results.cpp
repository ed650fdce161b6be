#include "vdbmesh/write/write_results.h"

#include "vdbmesh/util/atomic_file.h"

#include "util/text_output.h"

#include <cmath>

namespace vdbmesh {

namespace {

// VTK_PYRAMID and VTK_QUADRATIC_PYRAMID from a brick whose top face is one node.
bool
collapsedBrick(const InpElementBlock& block, std::size_t e)
{
    const int n = block.type->nodes;
    if (n != 8 && n != 20) return false;
    const std::uint32_t* c = &block.connectivity[e * std::size_t(n)];
    return c[4] == c[5] && c[4] == c[6] && c[4] == c[7];
}

template<typename T>
void
putBlock(detail::TextOutput& out, const std::vector<T>& data)
{
    const std::uint64_t bytes = data.size() * sizeof(T);
    out.put(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    out.put(reinterpret_cast<const char*>(data.data()), bytes);
}

}  // namespace

double
vonMises(const double* s)
{
    const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
    return std::sqrt(
        0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

void
writeResultsVtu(
    const std::string& path, const InpDeck& deck, const std::map<std::string, FrdField>& fields)
{
    std::vector<std::int64_t> connectivity, offsets;
    std::vector<std::uint8_t> types;
    for (const auto& block : deck.elements) {
        const int n = block.type->nodes;
        for (std::size_t e = 0; e < block.ids.size(); ++e) {
            const std::uint32_t* c = &block.connectivity[e * std::size_t(n)];
            if (collapsedBrick(block, e)) {
                for (int i = 0; i < 5; ++i) connectivity.push_back(c[i]);
                if (n == 20) {
                    for (int i : {8, 9, 10, 11, 16, 17, 18, 19}) connectivity.push_back(c[i]);
                }
                types.push_back(n == 20 ? 27 : 14);
            } else {
                for (int i = 0; i < n; ++i) connectivity.push_back(c[i]);
                types.push_back(std::uint8_t(block.type->vtkType));
            }
            offsets.push_back(std::int64_t(connectivity.size()));
        }
    }
    // Nodal fields on the deck's nodes (zero where the solver gave none, e.g. unused nodes).
    struct Array
    {
        std::string name;
        int components;
        std::vector<double> values;
    };
    std::vector<Array> arrays;
    auto spread = [&](const FrdField& f, const std::string& name) {
        Array a{name, f.components,
            std::vector<double>(deck.nodeCount() * std::size_t(f.components), 0.0)};
        for (std::size_t i = 0; i < f.nodes.size(); ++i) {
            const auto at = deck.nodeIndex.find(f.nodes[i]);
            if (at == deck.nodeIndex.end()) continue;
            for (int k = 0; k < f.components; ++k)
                a.values[at->second * std::size_t(f.components) + k] =
                    f.values[i * std::size_t(f.components) + k];
        }
        arrays.push_back(std::move(a));
    };
    if (fields.count("DISP")) spread(fields.at("DISP"), "U");
    if (fields.count("STRESS") && fields.at("STRESS").components == 6) {
        spread(
            fields.at("STRESS"), "S");  // frd's xx yy zz xy yz zx is VTK's symmetric tensor order
        const auto& s = arrays.back().values;
        Array mises{"von_mises", 1, std::vector<double>(deck.nodeCount())};
        for (std::size_t i = 0; i < deck.nodeCount(); ++i) mises.values[i] = vonMises(&s[6 * i]);
        arrays.push_back(std::move(mises));
    }
    if (fields.count("FORC")) spread(fields.at("FORC"), "RF");

    AtomicFile file(path);
    detail::TextOutput out(file.temporaryPath(), path);
    std::uint64_t offset = 0;
    auto next = [&](std::uint64_t bytes) {
        const std::uint64_t at = offset;
        offset += sizeof(std::uint64_t) + bytes;
        return std::to_string(at);
    };
    const std::string pointsAt = next(deck.nodes.size() * 8);
    const std::string connectivityAt = next(connectivity.size() * 8);
    const std::string offsetsAt = next(offsets.size() * 8);
    const std::string typesAt = next(types.size());
    std::string xml = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                      "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" +
        std::to_string(deck.nodeCount()) + "\" NumberOfCells=\"" + std::to_string(types.size()) +
        "\">\n      <PointData" +
        (arrays.empty() ? std::string() : " Scalars=\"" + arrays.back().name + "\"") + ">\n";
    for (const auto& a : arrays) {
        xml += "        <DataArray type=\"Float64\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
            std::to_string(a.components) + "\" format=\"appended\" offset=\"" +
            next(a.values.size() * 8) + "\"/>\n";
    }
    xml += "      </PointData>\n      <Points>\n"
           "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
           "offset=\"" +
        pointsAt +
        "\"/>\n"
        "      </Points>\n      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" +
        connectivityAt +
        "\"/>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" +
        offsetsAt +
        "\"/>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" +
        typesAt +
        "\"/>\n"
        "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n  "
        " _";
    out.put(xml);
    putBlock(out, deck.nodes);
    putBlock(out, connectivity);
    putBlock(out, offsets);
    putBlock(out, types);
    for (const auto& a : arrays) putBlock(out, a.values);
    out.put("\n  </AppendedData>\n</VTKFile>\n");
    out.close();
    file.commit();
}

}  // namespace vdbmesh
