#include "vdbmesh/prepare_field.h"

#include "vdbmesh/components.h"
#include "vdbmesh/errors.h"
#include "vdbmesh/inside_rule.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace vdbmesh {

namespace {

// World point -> nearest voxel index, by inverting direction * spacing (orthonormal direction).
bool
worldToVoxel(const DenseImage& image, const std::array<double, 3>& p, std::size_t& index)
{
    const auto idx = image.geometry.worldToIndex(p);
    long ijk[3];
    for (int c = 0; c < 3; ++c) {
        ijk[c] = std::lround(idx[c]);
        if (ijk[c] < 0 || ijk[c] >= image.dims[c]) return false;
    }
    index = image.index(int(ijk[0]), int(ijk[1]), int(ijk[2]));
    return true;
}

PrepareReport::Part
part(const DenseImage& image, const ComponentLabels& labels, std::int32_t id, double voxelVolume)
{
    PrepareReport::Part p;
    p.voxels = labels.sizes[std::size_t(id)];
    p.volumeMm3 = double(p.voxels) * voxelVolume;
    const std::size_t first = labels.firstVoxel[std::size_t(id)];
    const int nx = image.dims[0], ny = image.dims[1];
    p.worldPoint = image.geometry.indexToWorld(double(first % nx), double((first / nx) % ny), double(first / (std::size_t(nx) * ny)));
    return p;
}

}  // namespace

PrepareReport
prepareField(DenseImage& image, const PrepareParams& params)
{
    PrepareReport report;
    const double voxelVolume = image.geometry.spacing[0] * image.geometry.spacing[1] * image.geometry.spacing[2];
    if (!std::isnan(params.hysteresisLow)) {
        if (!(params.hysteresisLow < params.iso)) throw UsageError("--hysteresis must be below --iso");
        std::vector<std::uint8_t> candidate(image.values.size());
        for (std::size_t i = 0; i < candidate.size(); ++i) candidate[i] = isInside(image.values[i], params.hysteresisLow);
        const ComponentLabels grown = labelComponents(candidate, image.dims, 1, Connectivity::FACE_EDGE_18);
        std::vector<bool> seeded(grown.sizes.size(), false);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            if (grown.id[i] >= 0 && isInside(image.values[i], params.iso)) seeded[std::size_t(grown.id[i])] = true;
        }
        const float iso = float(params.iso);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            if (grown.id[i] >= 0 && seeded[std::size_t(grown.id[i])] && !isInside(image.values[i], params.iso)) {
                image.values[i] = std::max(image.values[i], iso);
                ++report.grownVoxels;
            }
        }
    }
    std::vector<std::uint8_t> inside(image.values.size());
    for (std::size_t i = 0; i < inside.size(); ++i) inside[i] = isInside(image.values[i], params.iso);

    const ComponentLabels solid = labelComponents(inside, image.dims, 1, Connectivity::FACE_EDGE_18);
    std::vector<std::int32_t> order(solid.sizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return solid.sizes[std::size_t(a)] > solid.sizes[std::size_t(b)]; });
    for (auto id : order) report.components.push_back(part(image, solid, id, voxelVolume));

    // Which inside components stay.
    std::vector<bool> keep(solid.sizes.size(), true);
    if (params.keepLargest && !order.empty()) {
        std::fill(keep.begin(), keep.end(), false);
        keep[std::size_t(order.front())] = true;
    }
    if (!params.seeds.empty()) {
        std::vector<bool> seeded(solid.sizes.size(), false);
        for (const auto& s : params.seeds) {
            std::size_t v = 0;
            std::ostringstream where;
            where << s[0] << "," << s[1] << "," << s[2];
            if (!worldToVoxel(image, s, v)) throw UsageError("--seed " + where.str() + " mm lies outside the scan");
            if (solid.id[v] < 0) throw UsageError("--seed " + where.str() + " mm is not inside (value < iso)");
            seeded[std::size_t(solid.id[v])] = true;
        }
        for (std::size_t c = 0; c < keep.size(); ++c) keep[c] = keep[c] && seeded[c];
    }
    for (std::size_t c = 0; c < keep.size(); ++c) {
        if (keep[c] && double(solid.sizes[c]) * voxelVolume < params.minVolumeMm3) keep[c] = false;
    }
    const float background = *std::min_element(image.values.begin(), image.values.end());
    for (std::size_t c = 0; c < keep.size(); ++c) {
        if (!keep[c]) {
            ++report.removedComponents;
            report.removedVoxels += solid.sizes[c];
        }
    }
    for (std::size_t i = 0; i < inside.size(); ++i) {
        if (inside[i] && !keep[std::size_t(solid.id[i])]) {
            image.values[i] = background;
            inside[i] = 0;
        }
    }

    // Cavities: outside components (6-connected, the mesh's outside connectivity) that do not
    // reach the border, after removal.
    // Voxel ids of the outside (4 bytes a voxel, most of the scan) only when filling.
    const ComponentLabels empty = labelComponents(inside, image.dims, 0, Connectivity::FACE_6, params.fillCavities);
    const float filled = float(params.iso);
    for (std::size_t c = 0; c < empty.sizes.size(); ++c) {
        if (empty.touchesBorder[c]) continue;
        report.cavities.push_back(part(image, empty, std::int32_t(c), voxelVolume));
        if (!params.fillCavities) continue;
        ++report.filledCavities;
        report.filledVoxels += empty.sizes[c];
    }
    if (params.fillCavities) {
        for (std::size_t i = 0; i < inside.size(); ++i) {
            const auto id = empty.id[i];
            if (id >= 0 && !empty.touchesBorder[std::size_t(id)]) image.values[i] = std::max(image.values[i], filled);
        }
    }
    return report;
}

}  // namespace vdbmesh
