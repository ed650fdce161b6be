#include "support/fe_cylinder.h"

#include "support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace vdbmesh::test {

void
writeValidationCylinder(const TempDir& dir, double voxel)
{
    const int across = int(std::ceil(32 / voxel)), along = int(std::ceil(48 / voxel));
    const std::string spacing =
        std::to_string(voxel) + "," + std::to_string(voxel) + "," + std::to_string(voxel);
    const auto r = runCommand(cliPath() + " phantom cylinder --dims " + std::to_string(across) +
            "," + std::to_string(across) + "," + std::to_string(along) + " --spacing " + spacing +
            " --radius 12 --length 40 -o cyl.nii.gz -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
}

void
solveCylinder(
    const TempDir& dir, const std::string& name, const std::string& meshOptions, SolvedDeck& out)
{
    auto r = runCommand(cliPath() + " mesh cyl.nii.gz " + meshOptions + " --dialect calculix -o " +
            name + ".inp -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCommand(
        cliPath() + " fe-run " + name + ".inp --report " + name + ".json -q", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream report(dir.file(name + ".json"));
    out.report = nlohmann::json::parse(report);
    out.deck = readInpDeck(dir.file(name + ".inp"));
    out.dat = readCcxDat(dir.file(name + ".dat"));
    out.zmin = 1e300;
    out.zmax = -1e300;
    for (std::size_t i = 0; i < out.deck.nodeCount(); ++i) {
        out.zmin = std::min(out.zmin, out.deck.nodes[3 * i + 2]);
        out.zmax = std::max(out.zmax, out.deck.nodes[3 * i + 2]);
    }
}

ShearCheck
checkSurfaceShear(const SolvedDeck& solved, double shearModulus, double angle, double tolerance)
{
    // Element centroids over the distinct corner nodes (a collapsed brick counts its apex once).
    std::map<std::uint64_t, std::array<double, 3>> centroid;
    for (const auto& block : solved.deck.elements) {
        const int n = block.type->nodes, corners = n == 10 ? 4 : n == 20 ? 8 : n;
        for (std::size_t e = 0; e < block.ids.size(); ++e) {
            std::set<std::uint32_t> nodes(
                &block.connectivity[e * n], &block.connectivity[e * n] + corners);
            std::array<double, 3> c{0, 0, 0};
            for (auto v : nodes)
                for (int a = 0; a < 3; ++a)
                    c[a] += solved.deck.nodes[3 * std::size_t(v) + a] / double(nodes.size());
            centroid[block.ids[e]] = c;
        }
    }
    const auto& points = solved.dat.stresses.at("SURFACE_ELEMENTS");
    // Element-mean tau_theta_z = t . sigma . z with t the tangential direction at the centroid.
    std::map<std::uint64_t, std::pair<double, int>> mean;
    const auto& centre = solved.deck.load.centre;
    for (std::size_t i = 0; i < points.elements.size(); ++i) {
        const auto& c = centroid.at(points.elements[i]);
        const double x = c[0] - centre[0], y = c[1] - centre[1], r = std::hypot(x, y);
        const double* s = &points.values[6 * i];  // xx yy zz xy xz yz
        auto& m = mean[points.elements[i]];
        m.first += (-y / r) * s[4] + (x / r) * s[5];
        m.second += 1;
    }
    ShearCheck check;
    const double L = solved.length();
    for (const auto& [element, m] : mean) {
        const auto& c = centroid.at(element);
        if (c[2] < solved.zmin + L / 4 || c[2] > solved.zmax - L / 4) continue;
        const double rc = std::hypot(c[0] - centre[0], c[1] - centre[1]);
        const double expected = shearModulus * angle * rc / L;
        ++check.elements;
        if (std::abs(m.first / m.second - expected) <= tolerance * expected) ++check.within;
    }
    return check;
}

}  // namespace vdbmesh::test
