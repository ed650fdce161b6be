#include "vdbmesh/prepare/prepare_field.h"

#include "vdbmesh/mesher/inside_rule.h"
#include "vdbmesh/prepare/voxel_components.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace vdbmesh {

namespace {

PrepareReport::Part
part(const std::array<int, 3>& dims, const ScanGeometry& geometry, const RunComponents& labels,
    std::size_t id, double voxelVolume)
{
    PrepareReport::Part p;
    p.voxels = labels.sizes[id];
    p.volumeMm3 = double(p.voxels) * voxelVolume;
    const std::uint64_t first = labels.firstVoxel[id];
    const std::uint64_t nx = std::uint64_t(dims[0]), ny = std::uint64_t(dims[1]);
    p.worldPoint = geometry.indexToWorld(
        double(first % nx), double((first / nx) % ny), double(first / (nx * ny)));
    return p;
}

// The runs of `from` whose component passes `take`, row by row.
template<typename Take>
MaskRuns
selectRuns(const MaskRuns& from, const RunComponents& labels, Take take)
{
    MaskRuns out;
    out.dims = from.dims;
    out.rowStart.reserve(from.rowStart.size());
    std::vector<MaskRuns::Run> row;
    for (std::uint64_t r = 0; r < from.rowCount(); ++r) {
        row.clear();
        for (std::uint64_t i = from.rowStart[r]; i < from.rowStart[r + 1]; ++i) {
            if (take(std::size_t(labels.runId[i]))) row.push_back(from.runs[i]);
        }
        out.addRow(row.data(), row.data() + row.size());
    }
    return out;
}

template<typename Apply>
void
forEachVoxel(const MaskRuns& runs, Apply apply)
{
    const std::uint64_t nx = std::uint64_t(runs.dims[0]);
    for (std::uint64_t r = 0; r < runs.rowCount(); ++r) {
        for (std::uint64_t i = runs.rowStart[r]; i < runs.rowStart[r + 1]; ++i) {
            for (std::int32_t x = runs.runs[i].begin; x < runs.runs[i].end; ++x)
                apply(r * nx + std::uint64_t(x));
        }
    }
}

}  // namespace

std::uint64_t
islandMinimumVoxels(const PrepareParams& params, double voxelVolumeMm3, std::uint64_t largestVoxels)
{
    if (params.minVolumeMm3) {
        // The smallest voxel count whose volume is not below the minimum (as the volume
        // comparison would decide it, whatever the rounding of the quotient).
        const double minimum = *params.minVolumeMm3;
        const double quotient = std::floor(minimum / voxelVolumeMm3);
        if (!(quotient < 9e18)) return std::numeric_limits<std::uint64_t>::max();
        std::uint64_t n = quotient > 0 ? std::uint64_t(quotient) : 0;
        while (n > 0 && double(n - 1) * voxelVolumeMm3 >= minimum) --n;
        while (double(n) * voxelVolumeMm3 < minimum) ++n;
        return n;
    }
    const double share = std::ceil(params.islandFraction * double(largestVoxels));
    return std::max(std::uint64_t(std::max(params.islandVoxels, 0)), std::uint64_t(share));
}

PreparePlan
planPreparation(const MaskRuns& inside, const ScanGeometry& geometry, const PrepareParams& params)
{
    PreparePlan plan;
    PrepareReport& report = plan.report;
    const auto& dims = inside.dims;
    const double voxelVolume = geometry.spacing[0] * geometry.spacing[1] * geometry.spacing[2];
    const RunComponents solid = labelRuns(inside, Connectivity::FACE_EDGE_18);
    std::vector<std::size_t> order(solid.sizes.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
        [&](auto a, auto b) { return solid.sizes[a] > solid.sizes[b]; });
    for (auto id : order) report.components.push_back(part(dims, geometry, solid, id, voxelVolume));

    // Which inside components stay.
    std::vector<bool> keep(solid.sizes.size(), true);
    if (params.keepLargest && !order.empty()) {
        std::fill(keep.begin(), keep.end(), false);
        keep[order.front()] = true;
    }
    if (!params.seeds.empty()) {
        std::vector<bool> seeded(solid.sizes.size(), false);
        for (const auto& s : params.seeds) {
            std::ostringstream where;
            where << s[0] << "," << s[1] << "," << s[2];
            // World point -> nearest voxel, by inverting direction * spacing (orthonormal).
            const auto idx = geometry.worldToIndex(s);
            long ijk[3];
            for (int c = 0; c < 3; ++c) {
                ijk[c] = std::lround(idx[c]);
                if (ijk[c] < 0 || ijk[c] >= dims[c])
                    throw ParameterError("prepare.seeds", where.str(),
                        "{prepare.seeds} " + where.str() + " mm lies outside the scan");
            }
            const std::int64_t run =
                inside.runAt(std::uint64_t(ijk[1] + long(dims[1]) * ijk[2]), std::int32_t(ijk[0]));
            if (run < 0)
                throw ParameterError("prepare.seeds", where.str(),
                    "{prepare.seeds} " + where.str() + " mm is not inside (value < iso)");
            seeded[std::size_t(solid.runId[std::size_t(run)])] = true;
        }
        for (std::size_t c = 0; c < keep.size(); ++c) keep[c] = keep[c] && seeded[c];
    }
    const std::uint64_t largest = order.empty() ? 0 : solid.sizes[order.front()];
    report.islandMinimumVoxels = islandMinimumVoxels(params, voxelVolume, largest);
    for (std::size_t c = 0; c < keep.size(); ++c) {
        if (keep[c] && solid.sizes[c] < report.islandMinimumVoxels) keep[c] = false;
        if (keep[c]) continue;
        ++report.removedComponents;
        report.removedVoxels += solid.sizes[c];
    }
    plan.removed = selectRuns(inside, solid, [&](std::size_t c) { return !keep[c]; });

    // Cavities: outside components (6-connected, the mesh's outside connectivity) that do not
    // reach the border, after removal.
    const MaskRuns outside =
        complementRuns(selectRuns(inside, solid, [&](std::size_t c) { return bool(keep[c]); }));
    const RunComponents empty = labelRuns(outside, Connectivity::FACE_6);
    for (std::size_t c = 0; c < empty.sizes.size(); ++c) {
        if (empty.touchesBorder[c]) continue;
        report.cavities.push_back(part(dims, geometry, empty, c, voxelVolume));
        if (!params.fillCavities) continue;
        ++report.filledCavities;
        report.filledVoxels += empty.sizes[c];
    }
    plan.filled = selectRuns(outside, empty,
        [&](std::size_t c) { return params.fillCavities && !empty.touchesBorder[c]; });
    return plan;
}

PrepareReport
prepareField(DenseImage& image, const PrepareParams& params)
{
    std::uint64_t grownVoxels = 0;
    if (!std::isnan(params.hysteresisLow)) {
        if (!(params.hysteresisLow < params.iso))
            throw ParameterError("prepare.hysteresisLow", parameterValue(params.hysteresisLow),
                "{prepare.hysteresisLow} must be below {prepare.iso}");
        std::vector<std::uint8_t> candidate(image.values.size());
        for (std::size_t i = 0; i < candidate.size(); ++i)
            candidate[i] = isInside(image.values[i], params.hysteresisLow);
        const ComponentLabels grown =
            labelComponents(candidate, image.dims, 1, Connectivity::FACE_EDGE_18);
        std::vector<bool> seeded(grown.sizes.size(), false);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            if (grown.id[i] >= 0 && isInside(image.values[i], params.iso))
                seeded[std::size_t(grown.id[i])] = true;
        }
        const float iso = float(params.iso);
        for (std::size_t i = 0; i < candidate.size(); ++i) {
            if (grown.id[i] >= 0 && seeded[std::size_t(grown.id[i])] &&
                !isInside(image.values[i], params.iso)) {
                image.values[i] = std::max(image.values[i], iso);
                ++grownVoxels;
            }
        }
    }
    std::vector<std::uint8_t> inside(image.values.size());
    for (std::size_t i = 0; i < inside.size(); ++i)
        inside[i] = isInside(image.values[i], params.iso);
    const PreparePlan plan =
        planPreparation(maskRuns(inside, image.dims, 1), image.geometry, params);
    inside = {};

    const float background = *std::min_element(image.values.begin(), image.values.end());
    forEachVoxel(plan.removed, [&](std::uint64_t i) { image.values[i] = background; });
    const float filled = float(params.iso);
    forEachVoxel(
        plan.filled, [&](std::uint64_t i) { image.values[i] = std::max(image.values[i], filled); });
    PrepareReport report = plan.report;
    report.grownVoxels = grownVoxels;
    return report;
}

}  // namespace vdbmesh
