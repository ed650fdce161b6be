#include "vdbmesh/quality/sdf_sweep.h"

#include "vdbmesh/mesher/lattice_edge.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vdbmesh {

std::vector<SweepRow>
sweepSdf(const Scan& scan, MeshParams mesher, const ImproveParams& improve,
    const std::vector<double>& sdfs, const QualityCriteria& criteria)
{
    // The reference is never improved: the SDF-1 surface is where its edge nodes are. Nodes
    // pair up by their lattice edge, since the topology does not depend on the SDF, a warp
    // only removes nodes, and each node's edge is read after the warp, before the relaxation
    // moves any (a moved node may sit nearer another edge's line).
    MeshParams referenceParams = mesher;
    referenceParams.sdf = 1.0;
    const VolumeMesh reference = meshScan(scan, referenceParams);
    const double voxel = std::cbrt(
        std::abs(scan.geometry.spacing[0] * scan.geometry.spacing[1] * scan.geometry.spacing[2]));
    auto nodeAt = [](const VolumeMesh& m, std::uint64_t v) {
        return std::array<double, 3>{m.nodes[3 * v], m.nodes[3 * v + 1], m.nodes[3 * v + 2]};
    };
    auto edgeNodeEdges = [&](const VolumeMesh& m) {  // each edge node's lattice edge, in order
        std::vector<std::uint64_t> keys;
        for (std::uint64_t v = m.cornerNodes; v < m.cornerNodes + m.edgeNodes; ++v)
            keys.push_back(latticeEdgeOf(scan.geometry, nodeAt(m, v)).key());
        return keys;
    };
    std::vector<std::pair<std::uint64_t, std::uint64_t>> referenceEdges;  // lattice edge key, node
    const std::vector<std::uint64_t> referenceKeys = edgeNodeEdges(reference);
    for (std::uint64_t v = 0; v < referenceKeys.size(); ++v)
        referenceEdges.emplace_back(referenceKeys[v], reference.cornerNodes + v);
    std::sort(referenceEdges.begin(), referenceEdges.end());
    const bool improves = improve.warpAlpha > 0.0 || improve.passes(mesher.mode) > 0;
    std::vector<SweepRow> rows;
    for (const double sdf : sdfs) {
        mesher.sdf = sdf;
        const bool plain = sdf == 1.0 && !improves;
        VolumeMesh mesh = plain ? reference : meshScan(scan, mesher);
        std::vector<std::uint64_t> edges;
        if (improves) {
            improveMesh(mesh, scan.geometry, mesher.mode, improve, mesher.progress,
                [&](const VolumeMesh& warped) { edges = edgeNodeEdges(warped); });
        } else {
            edges = edgeNodeEdges(mesh);
        }
        const MeshQuality q = measureMeshQuality(mesh, criteria);
        SweepRow row;
        row.sdf = sdf;
        row.elements = q.elements;
        row.errors = q.errors;
        row.warnings = q.warnings;
        row.strictWarnings = q.strictWarnings;
        row.volume = q.volume;
        for (const auto& t : q.types) {
            if (t.type != "C3D8" && t.type != "C3D20R") {
                row.cutCellElements += t.elements;
                row.cutCellWarnings += t.warnings;
            }
        }
        double sum = 0;
        for (std::uint64_t v = mesh.cornerNodes; v < mesh.cornerNodes + mesh.edgeNodes; ++v) {
            const auto p = nodeAt(mesh, v);
            const std::uint64_t key = edges[v - mesh.cornerNodes];
            const auto it = std::lower_bound(referenceEdges.begin(), referenceEdges.end(),
                std::make_pair(key, std::uint64_t(0)));
            if (it == referenceEdges.end() || it->first != key)
                throw std::logic_error("sweepSdf: an edge node has no SDF-1 twin");
            const auto r = nodeAt(reference, it->second);
            const double d = std::hypot(p[0] - r[0], p[1] - r[1], p[2] - r[2]) / voxel;
            sum += d;
            row.maxShift = std::max(row.maxShift, d);
        }
        row.meanShift = mesh.edgeNodes ? sum / double(mesh.edgeNodes) : 0.0;
        rows.push_back(row);
    }
    return rows;
}

std::vector<double>
parseSdfList(const std::string& text)
{
    std::vector<double> out;
    auto number = [&](const std::string& s) {
        try {
            std::size_t used = 0;
            const double v = std::stod(s, &used);
            if (used != s.size() || !(v >= 0 && v <= 1)) throw std::invalid_argument(s);
            return v;
        } catch (const std::logic_error&) {
            throw ParameterError("sweep.sdfs", text,
                "{sweep.sdfs} " + text + ": expected values in [0, 1] as a:b:step or a,b,c");
        }
    };
    if (std::count(text.begin(), text.end(), ':') == 2) {
        const auto c1 = text.find(':'), c2 = text.find(':', c1 + 1);
        const double a = number(text.substr(0, c1)), b = number(text.substr(c1 + 1, c2 - c1 - 1)),
                     step = number(text.substr(c2 + 1));
        if (!(step > 0) || b < a)
            throw ParameterError("sweep.sdfs", text,
                "{sweep.sdfs} " + text + ": expected a <= b and a positive step");
        // Each SDF is a whole mesh: a step so small that the count overflows is a typo.
        const double count = std::floor((b - a) / step + 1e-9);
        if (!(count < kMaxSweepSdfs))
            throw ParameterError("sweep.sdfs", text,
                "{sweep.sdfs} " + text + ": more than " + std::to_string(kMaxSweepSdfs) +
                    " values");
        const int n = int(count);
        for (int i = 0; i <= n; ++i) out.push_back(std::round((a + i * step) * 1e12) / 1e12);
    } else {
        std::istringstream s(text);
        std::string item;
        while (std::getline(s, item, ',')) out.push_back(number(item));
    }
    if (out.empty())
        throw ParameterError("sweep.sdfs", text, "{sweep.sdfs} " + text + ": no values");
    return out;
}

std::string
sweepCsv(const std::vector<SweepRow>& rows)
{
    std::string out = "sdf,elements,cut_cell_elements,errors,warnings,warnings_percent,warnings_"
                      "percent_of_cut_cells,"
                      "strict_warnings,volume_mm3,mean_shift_voxels,max_shift_voxels\n";
    char line[512];
    for (const auto& r : rows) {
        std::snprintf(line, sizeof line, "%g,%llu,%llu,%llu,%llu,%.4f,%.4f,%llu,%.10g,%.6f,%.6f\n",
            r.sdf, static_cast<unsigned long long>(r.elements),
            static_cast<unsigned long long>(r.cutCellElements),
            static_cast<unsigned long long>(r.errors), static_cast<unsigned long long>(r.warnings),
            r.elements ? 100.0 * double(r.warnings) / double(r.elements) : 0.0,
            r.cutCellElements ? 100.0 * double(r.cutCellWarnings) / double(r.cutCellElements) : 0.0,
            static_cast<unsigned long long>(r.strictWarnings), r.volume, r.meanShift, r.maxShift);
        out += line;
    }
    return out;
}

std::string
sweepSvg(const std::vector<SweepRow>& rows, const std::string& title, bool paper)
{
    // Plot area 60..560 x 40..340; warnings on the left axis, mean shift on the right.
    double top = 1.0, shiftTop = 0.1;
    for (const auto& r : rows) {
        top = std::max(top, r.elements ? 100.0 * double(r.warnings) / double(r.elements) : 0.0);
        shiftTop = std::max(shiftTop, r.meanShift);
    }
    if (paper) top = std::max(top, 9.9);
    top = std::ceil(top * 1.1);
    auto x = [](double sdf) { return 60 + 500 * sdf; };
    auto y = [&](double v, double t) { return 340 - 300 * v / t; };
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"400\" "
         "font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"640\" height=\"400\" fill=\"white\"/>\n"
      << "<text x=\"320\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n"
      << "<line x1=\"60\" y1=\"340\" x2=\"560\" y2=\"340\" stroke=\"black\"/><line x1=\"60\" "
         "y1=\"40\" x2=\"60\" y2=\"340\" stroke=\"black\"/>"
      << "<line x1=\"560\" y1=\"40\" x2=\"560\" y2=\"340\" stroke=\"black\"/>\n";
    for (int i = 0; i <= 10; ++i) {
        s << "<text x=\"" << x(i / 10.0) << "\" y=\"356\" text-anchor=\"middle\">" << i / 10.0
          << "</text>\n";
    }
    for (int i = 0; i <= 5; ++i) {
        s << "<text x=\"54\" y=\"" << y(top * i / 5, top) + 4 << "\" text-anchor=\"end\">"
          << top * i / 5 << "</text>"
          << "<text x=\"566\" y=\"" << y(shiftTop * i / 5, shiftTop) + 4 << "\">"
          << std::round(shiftTop * i / 5 * 1000) / 1000 << "</text>\n";
    }
    s << "<text x=\"310\" y=\"380\" text-anchor=\"middle\">SDF</text>\n"
      << "<text x=\"16\" y=\"190\" transform=\"rotate(-90 16 190)\" "
         "text-anchor=\"middle\">warnings (% of elements)</text>\n"
      << "<text x=\"626\" y=\"190\" transform=\"rotate(90 626 190)\" text-anchor=\"middle\">mean "
         "boundary shift (voxels)</text>\n";
    auto polyline = [&](const std::vector<std::pair<double, double>>& points, double t,
                        const char* colour, const char* dash) {
        s << "<polyline fill=\"none\" stroke=\"" << colour
          << "\" stroke-width=\"2\" stroke-dasharray=\"" << dash << "\" points=\"";
        for (const auto& [a, b] : points) s << x(a) << "," << y(b, t) << " ";
        s << "\"/>\n";
        for (const auto& [a, b] : points)
            s << "<circle cx=\"" << x(a) << "\" cy=\"" << y(b, t) << "\" r=\"3\" fill=\"" << colour
              << "\"/>\n";
    };
    std::vector<std::pair<double, double>> warnings, shift;
    for (const auto& r : rows) {
        warnings.push_back(
            {r.sdf, r.elements ? 100.0 * double(r.warnings) / double(r.elements) : 0.0});
        shift.push_back({r.sdf, r.meanShift});
    }
    polyline(warnings, top, "#c0392b", "none");
    polyline(shift, shiftTop, "#2471a3", "6,3");
    int legend = 60;
    s << "<text x=\"80\" y=\"" << legend << "\" fill=\"#c0392b\">warnings, vdbmesh</text>\n";
    s << "<text x=\"80\" y=\"" << legend + 16
      << "\" fill=\"#2471a3\">mean boundary shift from SDF 1</text>\n";
    if (paper) {
        polyline({{0, 0.29}, {0.2, 0.22}, {0.5, 0.95}, {1.0, 9.9}}, top, "#7f8c8d", "2,3");
        s << "<text x=\"80\" y=\"" << legend + 32
          << "\" fill=\"#7f8c8d\">warnings, Wang et al. 2005, Table 3</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

}  // namespace vdbmesh
