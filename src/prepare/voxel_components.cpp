// Connected components by union-find over runs: each row (fixed y and z) of the mask is cut into
// runs of equal voxels, runs are joined with the overlapping runs of the earlier neighbour rows,
// and the voxels take their run's component. Why runs: a CT row is a few runs, so the work and
// memory follow the runs, not the voxels (a breadth-first fill over the voxels took 40 s and a
// 2 GB queue for the outside of a 512x512x1000 scan).
#include "vdbmesh/prepare/voxel_components.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace vdbmesh {

namespace {

using Run = MaskRuns::Run;

struct RunForest
{
    std::vector<std::uint32_t> parent;

    std::uint32_t find(std::uint32_t r)
    {
        while (parent[r] != r) r = parent[r] = parent[parent[r]];
        return r;
    }
    // The root stays the smaller index: the run that comes first in raster order.
    void join(std::uint32_t a, std::uint32_t b)
    {
        a = find(a);
        b = find(b);
        if (a < b)
            parent[b] = a;
        else if (b < a)
            parent[a] = b;
    }
};

// Joins every run of row `row` with the runs of row `other` that it touches: overlapping in x,
// or, with `reach` 1, also diagonally adjacent in x.
void
joinRows(const std::vector<Run>& runs, const std::vector<std::uint64_t>& rowStart,
    std::uint64_t row, std::uint64_t other, int reach, RunForest& forest)
{
    std::uint64_t i = rowStart[row], j = rowStart[other];
    const std::uint64_t iEnd = rowStart[row + 1], jEnd = rowStart[other + 1];
    while (i < iEnd && j < jEnd) {
        const Run& a = runs[i];
        const Run& b = runs[j];
        if (a.begin < b.end + reach && b.begin < a.end + reach)
            forest.join(std::uint32_t(i), std::uint32_t(j));
        // Advance the run that ends first; the other may still touch the next one.
        if (a.end < b.end)
            ++i;
        else
            ++j;
    }
}

}  // namespace

void
MaskRuns::addRow(const std::uint8_t* row, std::uint8_t value)
{
    const std::int32_t nx = dims[0];
    for (std::int32_t x = 0; x < nx;) {
        if (row[x] != value) {
            ++x;
            continue;
        }
        const std::int32_t begin = x;
        while (x < nx && row[x] == value) ++x;
        runs.push_back({begin, x});
    }
    rowStart.push_back(runs.size());
}

void
MaskRuns::addRow(const Run* first, const Run* last)
{
    runs.insert(runs.end(), first, last);
    rowStart.push_back(runs.size());
}

std::int64_t
MaskRuns::runAt(std::uint64_t row, std::int32_t x) const
{
    const Run* first = runs.data() + rowStart[row];
    const Run* last = runs.data() + rowStart[row + 1];
    const Run* r = std::upper_bound(
        first, last, x, [](std::int32_t v, const Run& run) { return v < run.end; });
    return r != last && r->begin <= x ? std::int64_t(r - runs.data()) : -1;
}

MaskRuns
maskRuns(const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims, std::uint8_t value)
{
    MaskRuns out;
    out.dims = dims;
    const std::uint64_t rows = std::uint64_t(dims[1]) * std::uint64_t(dims[2]);
    out.rowStart.reserve(rows + 1);
    for (std::uint64_t r = 0; r < rows; ++r) out.addRow(&mask[r * std::uint64_t(dims[0])], value);
    return out;
}

MaskRuns
complementRuns(const MaskRuns& in)
{
    MaskRuns out;
    out.dims = in.dims;
    out.rowStart.reserve(in.rowStart.size());
    std::vector<Run> row;
    for (std::uint64_t r = 0; r < in.rowCount(); ++r) {
        row.clear();
        std::int32_t x = 0;
        for (std::uint64_t i = in.rowStart[r]; i < in.rowStart[r + 1]; ++i) {
            if (in.runs[i].begin > x) row.push_back({x, in.runs[i].begin});
            x = in.runs[i].end;
        }
        if (x < in.dims[0]) row.push_back({x, in.dims[0]});
        out.addRow(row.data(), row.data() + row.size());
    }
    return out;
}

RunComponents
labelRuns(const MaskRuns& mask, Connectivity connectivity)
{
    const std::int64_t nx = mask.dims[0], ny = mask.dims[1], nz = mask.dims[2];
    if (mask.rowCount() != std::uint64_t(ny * nz))
        throw std::invalid_argument("labelRuns: the mask's rows are incomplete");
    const auto& runs = mask.runs;
    const auto& rowStart = mask.rowStart;
    if (runs.size() >= std::uint64_t(UINT32_MAX))
        throw std::length_error("labelRuns: too many runs");

    RunForest forest;
    forest.parent.resize(runs.size());
    for (std::uint32_t i = 0; i < forest.parent.size(); ++i) forest.parent[i] = i;
    const bool edges = connectivity == Connectivity::FACE_EDGE_18;
    const int reach = edges ? 1 : 0;
    for (std::int64_t z = 0; z < nz; ++z) {
        for (std::int64_t y = 0; y < ny; ++y) {
            const std::uint64_t row = std::uint64_t(y + ny * z);
            if (y > 0) joinRows(runs, rowStart, row, row - 1, reach, forest);
            if (z > 0) joinRows(runs, rowStart, row, row - std::uint64_t(ny), reach, forest);
            if (edges && z > 0) {  // the y-z diagonals: edge neighbours (0, -1, -1) and (0, +1, -1)
                if (y > 0) joinRows(runs, rowStart, row, row - std::uint64_t(ny) - 1, 0, forest);
                if (y + 1 < ny)
                    joinRows(runs, rowStart, row, row - std::uint64_t(ny) + 1, 0, forest);
            }
        }
    }

    // Ids in the order of each component's first run, which is its root.
    RunComponents out;
    out.runId.assign(runs.size(), -1);
    for (std::int64_t z = 0; z < nz; ++z) {
        for (std::int64_t y = 0; y < ny; ++y) {
            const std::uint64_t row = std::uint64_t(y + ny * z);
            const bool borderRow = y == 0 || z == 0 || y == ny - 1 || z == nz - 1;
            for (std::uint64_t i = rowStart[row]; i < rowStart[row + 1]; ++i) {
                const std::uint32_t root = forest.find(std::uint32_t(i));
                if (out.runId[root] < 0) {
                    out.runId[root] = std::int32_t(out.sizes.size());
                    out.sizes.push_back(0);
                    out.firstVoxel.push_back(
                        row * std::uint64_t(nx) + std::uint64_t(runs[i].begin));
                    out.touchesBorder.push_back(false);
                }
                const std::size_t id = std::size_t(out.runId[root]);
                out.runId[i] = out.runId[root];
                out.sizes[id] += std::uint64_t(runs[i].end - runs[i].begin);
                if (borderRow || runs[i].begin == 0 || runs[i].end == nx)
                    out.touchesBorder[id] = true;
            }
        }
    }
    return out;
}

ComponentLabels
labelComponents(const std::vector<std::uint8_t>& mask, const std::array<int, 3>& dims,
    std::uint8_t value, Connectivity connectivity, bool voxelIds)
{
    const MaskRuns runs = maskRuns(mask, dims, value);
    RunComponents components = labelRuns(runs, connectivity);
    ComponentLabels out;
    out.sizes = std::move(components.sizes);
    out.firstVoxel = std::move(components.firstVoxel);
    out.touchesBorder = std::move(components.touchesBorder);
    if (!voxelIds) return out;
    const std::uint64_t nx = std::uint64_t(dims[0]);
    out.id.assign(mask.size(), -1);
    for (std::uint64_t row = 0; row < runs.rowCount(); ++row) {
        std::int32_t* ids = &out.id[row * nx];
        for (std::uint64_t i = runs.rowStart[row]; i < runs.rowStart[row + 1]; ++i) {
            for (std::int32_t x = runs.runs[i].begin; x < runs.runs[i].end; ++x)
                ids[x] = components.runId[i];
        }
    }
    return out;
}

}  // namespace vdbmesh
