#include "vdbmesh/fe/bone_materials.h"

#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/exact_sum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vdbmesh {

namespace {

double
trilinear(const DenseImage& img, const std::array<double, 3>& world)
{
    auto x = img.geometry.worldToIndex(world);
    for (int c = 0; c < 3; ++c) x[c] = std::clamp(x[c], 0.0, double(img.dims[c] - 1));
    int i0[3];
    double w[3];
    for (int a = 0; a < 3; ++a) {
        i0[a] = std::min(int(std::floor(x[a])), std::max(img.dims[a] - 2, 0));
        w[a] = img.dims[a] > 1 ? x[a] - i0[a] : 0.0;
    }
    double v = 0;
    for (int c = 0; c < 8; ++c) {
        const int d[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
        double weight = 1;
        int idx[3];
        for (int a = 0; a < 3; ++a) {
            weight *= d[a] ? w[a] : 1 - w[a];
            idx[a] = std::min(i0[a] + d[a], img.dims[a] - 1);
        }
        if (weight > 0) v += weight * img.values[img.index(idx[0], idx[1], idx[2])];
    }
    return v;
}

template<typename Fn>
void
forEachElement(const VolumeMesh& mesh, Fn&& fn)
{
    auto run = [&](const std::vector<std::uint32_t>& conn, int n) {
        for (std::size_t e = 0; e < conn.size(); e += std::size_t(n)) fn(&conn[e], n);
    };
    run(mesh.hexes, 8);
    run(mesh.tets, 4);
    run(mesh.pyramids, 5);
}

}  // namespace

std::vector<double>
centroidValues(const VolumeMesh& mesh, const DenseImage& scan)
{
    std::vector<double> out;
    out.reserve(mesh.elementCount());
    forEachElement(mesh, [&](const std::uint32_t* nodes, int n) {
        std::array<double, 3> c{0, 0, 0};
        for (int i = 0; i < n; ++i)
            for (int a = 0; a < 3; ++a) c[a] += mesh.nodes[3 * nodes[i] + a] / n;
        out.push_back(trilinear(scan, c));
    });
    return out;
}

void
assignBoneMaterials(
    const VolumeMesh& mesh, const DenseImage& scan, const BoneMaterialParams& p, FeModel& model)
{
    if (p.bins < 1 || p.bins > 999)
        throw ParameterError(
            "fe.bone.bins", std::to_string(p.bins), "{fe.bone.bins} must be 1..999");
    const std::vector<double> hu = centroidValues(mesh, scan);
    std::vector<double> modulus(hu.size());
    for (std::size_t e = 0; e < hu.size(); ++e) {
        const double rho = p.densityIntercept + p.densitySlope * hu[e];
        modulus[e] = rho > 0
            ? std::max(p.minimumModulus, p.modulusCoefficient * std::pow(rho, p.modulusExponent))
            : p.minimumModulus;
    }
    const auto [lo, hi] = std::minmax_element(modulus.begin(), modulus.end());
    const double width = (*hi - *lo) / p.bins;
    std::vector<ExactSum> sum(std::size_t(p.bins));  // exact: no order of the elements shows
    std::vector<std::size_t> count(std::size_t(p.bins), 0);
    model.elementMaterial.resize(modulus.size());
    for (std::size_t e = 0; e < modulus.size(); ++e) {
        const int b = width > 0 ? std::min(p.bins - 1, int((modulus[e] - *lo) / width)) : 0;
        model.elementMaterial[e] = std::uint16_t(b);
        sum[std::size_t(b)].add(modulus[e]);
        ++count[std::size_t(b)];
    }
    model.materials.clear();
    for (int b = 0; b < p.bins; ++b) {
        char name[16];
        std::snprintf(name, sizeof name, "BONE_%02d", b + 1);
        const double mean = count[std::size_t(b)]
            ? sum[std::size_t(b)].value() / double(count[std::size_t(b)])
            : *lo + (b + 0.5) * width;
        model.materials.push_back({name, mean, p.poissonRatio});
    }
}

void
assignHomogeneousMaterial(
    std::uint64_t elements, double youngsModulus, double poissonRatio, FeModel& model)
{
    if (!(youngsModulus > 0) || !(poissonRatio > -1 && poissonRatio < 0.5)) {
        throw ParameterError(
            "fe.material", "", "{fe.material} needs E > 0 (MPa) and -1 < nu < 0.5");
    }
    model.materials = {{"MATERIAL", youngsModulus, poissonRatio}};
    model.elementMaterial.assign(elements, 0);
}

void
overrideLabelMaterials(const VolumeMesh& mesh,
    const std::map<std::int32_t, std::pair<double, double>>& perLabel,
    const std::map<std::int32_t, std::string>& setNames, FeModel& model)
{
    if (perLabel.empty()) return;
    if (mesh.elementLabel.size() != mesh.elementCount())
        throw ParameterError(
            "fe.labelMaterials", "", "{fe.labelMaterials} needs {prepare.labelsFile}");
    for (const auto& [label, en] : perLabel) {
        const std::uint16_t index = std::uint16_t(model.materials.size());
        model.materials.push_back(
            {labelSetName(label, setNames) + "_MATERIAL", en.first, en.second});
        for (std::size_t e = 0; e < mesh.elementLabel.size(); ++e) {
            if (mesh.elementLabel[e] == label) model.elementMaterial[e] = index;
        }
    }
}

}  // namespace vdbmesh
