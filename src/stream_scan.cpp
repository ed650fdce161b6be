// The grid is built a slab of 8 slices (one leaf deep) at a time from a ring of 10 slices:
// the slab and one slice either side, which is all that "next to an inside voxel" needs.
// Only the voxels the mesher can read are stored, so the grid holds the bone and a one-voxel
// shell around it, not the soft tissue and noise a CT has everywhere else.
#include "vdbmesh/stream_scan.h"

#include "nifti_slices.h"

#include "vdbmesh/errors.h"
#include "vdbmesh/image_io.h"
#include "vdbmesh/inside_rule.h"

#include <openvdb/tools/ChangeBackground.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace vdbmesh {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int kSlab = int(Leaf::DIM);

// Slices z-1, z, z+1 of the ring are ORed, then dilated by one along x and along y: a voxel of
// `near` is set when any of its 27 neighbours (itself included) is inside.
void
nearInside(const std::uint8_t* below, const std::uint8_t* at, const std::uint8_t* above, int nx, int ny,
    std::vector<std::uint8_t>& scratch, std::uint8_t* near)
{
    const std::size_t plane = std::size_t(nx) * std::size_t(ny);
    scratch.resize(2 * plane);
    std::uint8_t* zOr = scratch.data();
    std::uint8_t* xOr = scratch.data() + plane;
    for (std::size_t i = 0; i < plane; ++i) zOr[i] = std::uint8_t(at[i] | (below ? below[i] : 0) | (above ? above[i] : 0));
    for (int y = 0; y < ny; ++y) {
        const std::uint8_t* in = zOr + std::size_t(y) * std::size_t(nx);
        std::uint8_t* out = xOr + std::size_t(y) * std::size_t(nx);
        for (int x = 0; x < nx; ++x) {
            out[x] = std::uint8_t(in[x] | (x > 0 ? in[x - 1] : 0) | (x + 1 < nx ? in[x + 1] : 0));
        }
    }
    for (int y = 0; y < ny; ++y) {
        std::uint8_t* out = near + std::size_t(y) * std::size_t(nx);
        const std::uint8_t* mid = xOr + std::size_t(y) * std::size_t(nx);
        const std::uint8_t* lo = y > 0 ? mid - nx : nullptr;
        const std::uint8_t* hi = y + 1 < ny ? mid + nx : nullptr;
        for (int x = 0; x < nx; ++x) out[x] = std::uint8_t(mid[x] | (lo ? lo[x] : 0) | (hi ? hi[x] : 0));
    }
}

}  // namespace

bool
canStreamScan(const std::string& path)
{
    std::error_code ec;
    if (!detail::isNiftiPath(path) || !std::filesystem::is_regular_file(path, ec)) return false;
    return detail::NiftiSliceReader(path).convertible();
}

StreamedScan
streamScan(const std::string& path, const PrepareParams& params, const std::function<void(const std::string&)>& onStage)
{
    if (!std::isnan(params.hysteresisLow)) throw std::invalid_argument("streamScan: hysteresis needs the whole image");
    const ImageHeader header = readImageHeader(path);
    detail::NiftiSliceReader reader(path);
    if (!reader.convertible() || reader.dims() != header.dims) {
        throw InputError(path + ": cannot be read slice by slice (its NIfTI header and ITK disagree on the size)");
    }
    openvdb::initialize();
    const int nx = header.dims[0], ny = header.dims[1], nz = header.dims[2];
    const std::size_t plane = std::size_t(nx) * std::size_t(ny);
    const int ringSlices = kSlab + 2;
    std::vector<float> values(plane * std::size_t(ringSlices));
    std::vector<std::uint8_t> inside(plane * std::size_t(ringSlices));
    auto slot = [&](int z) { return std::size_t(z % ringSlices) * plane; };

    MaskRuns insideRuns;
    insideRuns.dims = header.dims;
    insideRuns.rowStart.reserve(std::size_t(ny) * std::size_t(nz) + 1);
    // Per slice of the ring: its minimum and its inside runs, row by row, made in parallel and
    // appended in slice order.
    const std::size_t ringCount = std::size_t(ringSlices);
    std::vector<float> sliceMinimum(ringCount);
    std::vector<std::vector<MaskRuns::Run>> sliceRuns(ringCount);
    std::vector<std::vector<std::uint32_t>> sliceRowEnds(ringCount);
    float minimum = std::numeric_limits<float>::infinity();
    int slicesRead = 0;
    auto readSlices = [&](int upTo) {
        const int first = slicesRead;
        for (; slicesRead < upTo; ++slicesRead) reader.readSlice(&values[slot(slicesRead)]);
        tbb::parallel_for(first, upTo, [&](int z) {
            const float* v = &values[slot(z)];
            std::uint8_t* in = &inside[slot(z)];
            const std::size_t r = std::size_t(z % ringSlices);
            float m = std::numeric_limits<float>::infinity();
            for (std::size_t i = 0; i < plane; ++i) {
                m = std::min(m, v[i]);
                in[i] = isInside(v[i], params.iso);
            }
            sliceMinimum[r] = m;
            auto& runs = sliceRuns[r];
            auto& rowEnds = sliceRowEnds[r];
            runs.clear();
            rowEnds.clear();
            for (int y = 0; y < ny; ++y) {
                const std::uint8_t* row = in + std::size_t(y) * std::size_t(nx);
                for (std::int32_t x = 0; x < nx;) {
                    if (!row[x]) {
                        ++x;
                        continue;
                    }
                    const std::int32_t begin = x;
                    while (x < nx && row[x]) ++x;
                    runs.push_back({begin, x});
                }
                rowEnds.push_back(std::uint32_t(runs.size()));
            }
        });
        for (int z = first; z < upTo; ++z) {
            const std::size_t r = std::size_t(z % ringSlices);
            minimum = std::min(minimum, sliceMinimum[r]);
            std::uint32_t begin = 0;
            for (const std::uint32_t end : sliceRowEnds[r]) {
                insideRuns.addRow(sliceRuns[r].data() + begin, sliceRuns[r].data() + end);
                begin = end;
            }
        }
    };

    // A placeholder background: the minimum is known only at the end.
    auto grid = openvdb::FloatGrid::create(0.0f);
    std::vector<std::uint8_t> near(plane * std::size_t(kSlab));
    const int columnsX = (nx + kSlab - 1) / kSlab, columnsY = (ny + kSlab - 1) / kSlab;
    std::vector<Leaf*> leaves(std::size_t(columnsX) * std::size_t(columnsY));
    for (int z0 = 0; z0 < nz; z0 += kSlab) {
        const int z1 = std::min(z0 + kSlab, nz);
        readSlices(std::min(z1 + 1, nz));
        tbb::parallel_for(z0, z1, [&](int z) {
            thread_local std::vector<std::uint8_t> scratch;
            nearInside(z > 0 ? &inside[slot(z - 1)] : nullptr, &inside[slot(z)], z + 1 < nz ? &inside[slot(z + 1)] : nullptr, nx, ny,
                scratch, &near[std::size_t(z - z0) * plane]);
        });
        tbb::parallel_for(std::size_t(0), leaves.size(), [&](std::size_t column) {
            const int x0 = int(column % std::size_t(columnsX)) * kSlab, y0 = int(column / std::size_t(columnsX)) * kSlab;
            Leaf* leaf = nullptr;
            for (int z = z0; z < z1; ++z) {
                const std::uint8_t* n = &near[std::size_t(z - z0) * plane];
                const float* v = &values[slot(z)];
                for (int y = y0; y < std::min(y0 + kSlab, ny); ++y) {
                    for (int x = x0; x < std::min(x0 + kSlab, nx); ++x) {
                        const std::size_t i = std::size_t(x) + std::size_t(y) * std::size_t(nx);
                        if (!n[i]) continue;
                        if (!leaf) leaf = new Leaf(openvdb::Coord(x0, y0, z0), 0.0f);
                        leaf->setValueOn(openvdb::Coord(x, y, z), v[i]);
                    }
                }
            }
            leaves[column] = leaf;
        });
        for (Leaf*& leaf : leaves) {
            if (leaf) grid->tree().addLeaf(leaf);
            leaf = nullptr;
        }
    }
    openvdb::tools::changeBackground(grid->tree(), minimum);

    if (onStage) onStage("prepare");
    StreamedScan out;
    PreparePlan plan = planPreparation(insideRuns, header.geometry, params);
    insideRuns = {};
    auto acc = grid->getAccessor();
    auto forEachVoxel = [&](const MaskRuns& runs, auto apply) {
        for (std::uint64_t r = 0; r < runs.rowCount(); ++r) {
            const int y = int(r % std::uint64_t(ny)), z = int(r / std::uint64_t(ny));
            for (std::uint64_t i = runs.rowStart[r]; i < runs.rowStart[r + 1]; ++i) {
                for (int x = runs.runs[i].begin; x < runs.runs[i].end; ++x) apply(openvdb::Coord(x, y, z));
            }
        }
    };
    forEachVoxel(plan.removed, [&](const openvdb::Coord& c) { acc.setValueOff(c, minimum); });
    const float filled = float(params.iso);
    forEachVoxel(plan.filled, [&](const openvdb::Coord& c) { acc.setValue(c, std::max(acc.getValue(c), filled)); });
    out.report = std::move(plan.report);

    out.scan.indexBox = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(nx - 1, ny - 1, nz - 1));
    out.scan.geometry = header.geometry;
    setScanTransform(*grid, header.geometry);
    out.scan.grid = grid;
    return out;
}

}  // namespace vdbmesh
