// The grid is built a slab of 8 slices (one leaf deep) at a time from a ring of 18 slices:
// the slab and one slice either side, which is all that "next to an inside voxel" needs, and
// the next slab, which a reading thread fills meanwhile (reading is serial; the rest is not).
// Only the voxels the mesher can read are stored, so the grid holds the bone and a one-voxel
// shell around it, not the soft tissue and noise a CT has everywhere else.
#include "vdbmesh/read/stream_scan.h"

#include "read/dicom_slices.h"
#include "read/slice_source.h"

#include "vdbmesh/mesher/inside_rule.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/errors.h"

#include <openvdb/tools/ChangeBackground.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <future>
#include <limits>
#include <sstream>

namespace vdbmesh {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int kSlab = int(Leaf::DIM);

// The smallest float f with (double(v) >= iso) == (v >= f) for every float v: the comparison
// of isInside() without a conversion per voxel.
float
insideThreshold(double iso)
{
    if (std::isnan(iso))
        return std::numeric_limits<float>::infinity();  // nothing is >= NaN (values are finite)
    if (!(iso > -double(std::numeric_limits<float>::max())))
        return -std::numeric_limits<float>::infinity();
    if (!(iso <= double(std::numeric_limits<float>::max())))
        return std::numeric_limits<float>::infinity();
    float f = float(iso);
    if (double(f) < iso) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    while (f > -std::numeric_limits<float>::max() &&
        double(std::nextafter(f, -std::numeric_limits<float>::infinity())) >= iso) {
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    }
    return f;
}

// One pass over every voxel of a slice: its minimum, its inside flags (value >= threshold) and
// whether any value is NaN or infinite. This pass reads every voxel of the scan, so it is
// written for the vectorizer: restrict pointers, no early exit, and 16 running minima rather
// than one (GCC does not vectorize a float min reduction without -ffast-math).
struct SliceSummary
{
    float minimum = std::numeric_limits<float>::infinity();
    bool finite = true;
};

SliceSummary
summariseSlice(
    const float* __restrict values, std::size_t n, float threshold, std::uint8_t* __restrict inside)
{
    constexpr std::size_t kLanes = 16;
    float lane[kLanes];
    std::fill(lane, lane + kLanes, std::numeric_limits<float>::infinity());
    std::uint32_t nonFinite = 0;  // an exponent of all ones: NaN or infinity
    auto visit = [&](std::size_t i, float& least) {
        const float v = values[i];
        least = v < least ? v : least;
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        nonFinite |= std::uint32_t((bits & 0x7f800000u) == 0x7f800000u);
        inside[i] = v >= threshold;
    };
    std::size_t i = 0;
    for (; i + kLanes <= n; i += kLanes) {
        for (std::size_t j = 0; j < kLanes; ++j) visit(i + j, lane[j]);
    }
    for (; i < n; ++i) visit(i, lane[0]);
    SliceSummary out;
    for (const float m : lane) out.minimum = std::min(out.minimum, m);
    out.finite = nonFinite == 0;
    return out;
}

// Whether a row of up to one leaf's width holds a 1 (a full row is one 8-byte word).
bool
anyNear(const std::uint8_t* row, int width)
{
    if (width == kSlab) {
        std::uint64_t word;
        std::memcpy(&word, row, sizeof word);
        return word != 0;
    }
    return std::find(row, row + width, std::uint8_t(1)) != row + width;
}

// Memory for the ring of 18 float slices, 8 near-inside byte slices and a byte slice per
// thread: about 84 bytes a slice voxel, 7 slices at the 12 bytes a voxel of memory_guard.h.
// The grid grows with the bone actually read, which the file's size bounds.
constexpr std::size_t kHeldSlices = 7;

struct OpenedScan
{
    ImageHeader header;
    std::unique_ptr<detail::SliceSource> slices;
    std::string description;
    bool whole = false;
};

// The slices of `path`: a DICOM series file by file, a file by vdbmesh's own reader, or,
// where only ITK reads it, the image read whole.
OpenedScan
openScan(const std::string& path, const ReadOptions& read)
{
    OpenedScan out;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        detail::DicomSlices dicom = detail::openDicomSlices(path, read.seriesUid, kHeldSlices);
        out.header = dicom.header;
        out.slices = std::move(dicom.slices);
        out.description = describeDicomSeries(dicom.chosenUid, false);
        out.whole = dicom.whole;
        return out;
    }
    out.slices = detail::openImageSlices(path, kHeldSlices, out.header);
    if (!out.slices) {
        DenseImage image = readInputImage(path, read, &out.description);
        out.header.dims = image.dims;
        out.header.geometry = image.geometry;
        out.slices = std::make_unique<detail::DenseSlices>(std::move(image));
        out.whole = true;
        return out;
    }
    out.description = describeImageFile(out.header.geometryNote);
    return out;
}

}  // namespace

bool
canStreamScan(const std::string& path)
{
    std::error_code ec;
    return std::filesystem::is_directory(path, ec) || detail::hasImageSlices(path);
}

StreamedScan
streamScan(const std::string& path, const PrepareParams& params, const Progress& progress,
    const ReadOptions& read)
{
    if (!std::isnan(params.hysteresisLow))
        throw std::invalid_argument("streamScan: hysteresis needs the whole image");
    if (read.resampleSlices)
        throw std::invalid_argument("streamScan: resampling slices needs them all");
    OpenedScan opened = openScan(path, read);
    const ImageHeader& header = opened.header;
    detail::SliceSource& reader = *opened.slices;
    openvdb::initialize();
    const float threshold = insideThreshold(params.iso);
    const int nx = header.dims[0], ny = header.dims[1], nz = header.dims[2];
    const std::size_t plane = std::size_t(nx) * std::size_t(ny);
    const int ringSlices = 2 * kSlab + 2;
    std::vector<float> values(plane * std::size_t(ringSlices));
    auto slot = [&](int z) { return std::size_t(z % ringSlices) * plane; };

    MaskRuns insideRuns;
    insideRuns.dims = header.dims;
    insideRuns.rowStart.reserve(std::size_t(ny) * std::size_t(nz) + 1);
    // Per slice of the ring: its minimum and its inside runs, row by row, made in parallel and
    // appended in slice order.
    const std::size_t ringCount = std::size_t(ringSlices);
    std::vector<float> sliceMinimum(ringCount);
    std::vector<char> sliceFinite(ringCount);
    auto throwNonFinite = [&](const float* v, int z) {
        const std::size_t i =
            std::size_t(std::find_if(v, v + plane, [](float x) { return !std::isfinite(x); }) - v);
        std::ostringstream m;
        m << path << ": voxel value(s) are NaN or infinite (the first at index "
          << i % std::size_t(nx) << "," << i / std::size_t(nx) << "," << z << ")";
        throw InputError(m.str());
    };
    std::vector<std::vector<MaskRuns::Run>> sliceRuns(ringCount);
    std::vector<std::vector<std::uint32_t>> sliceRowEnds(ringCount);
    float minimum = std::numeric_limits<float>::infinity();
    int slicesRead = 0, slicesAnalysed = 0;
    auto readSlices = [&](int from, int upTo) {
        for (int z = from; z < upTo; ++z) reader.readSlice(&values[slot(z)]);
    };
    auto analyseSlices = [&](int upTo) {
        const int first = slicesAnalysed;
        slicesAnalysed = upTo;
        tbb::parallel_for(first, upTo, [&](int z) {
            const float* v = &values[slot(z)];
            thread_local std::vector<std::uint8_t> insidePlane;
            insidePlane.resize(plane);
            std::uint8_t* in = insidePlane.data();
            const std::size_t r = std::size_t(z % ringSlices);
            const SliceSummary summary = summariseSlice(v, plane, threshold, in);
            sliceMinimum[r] = summary.minimum;
            sliceFinite[r] = summary.finite;
            auto& runs = sliceRuns[r];
            auto& rowEnds = sliceRowEnds[r];
            runs.clear();
            rowEnds.clear();
            for (int y = 0; y < ny; ++y) {
                const std::uint8_t* row = in + std::size_t(y) * std::size_t(nx);
                for (std::int32_t x = 0; x < nx;) {
                    const void* next =
                        std::memchr(row + x, 1, std::size_t(nx - x));  // most of a row is outside
                    if (!next) break;
                    const std::int32_t begin =
                        std::int32_t(static_cast<const std::uint8_t*>(next) - row);
                    x = begin;
                    while (x < nx && row[x]) ++x;
                    runs.push_back({begin, x});
                }
                rowEnds.push_back(std::uint32_t(runs.size()));
            }
        });
        for (int z = first; z < upTo; ++z) {
            const std::size_t r = std::size_t(z % ringSlices);
            if (!sliceFinite[r])
                throwNonFinite(&values[slot(z)], z);  // the first such slice, whatever the threads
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
    std::future<void> nextSlices;
    for (int z0 = 0; z0 < nz; z0 += kSlab) {
        const int z1 = std::min(z0 + kSlab, nz);
        const int needed = std::min(z1 + 1, nz);
        if (nextSlices.valid()) nextSlices.get();
        if (slicesRead < needed) {  // the first slab
            readSlices(slicesRead, needed);
            slicesRead = needed;
        }
        analyseSlices(needed);
        // The next slab's slices, read while this one is built.
        const int readFrom = slicesRead, readTo = std::min(slicesRead + kSlab, nz);
        if (readFrom < readTo)
            nextSlices = std::async(std::launch::async, readSlices, readFrom, readTo);
        slicesRead = readTo;
        // Near an inside voxel: the runs of the 9 rows around, each widened by one along x.
        tbb::parallel_for(z0, z1, [&](int z) {
            std::uint8_t* out = &near[std::size_t(z - z0) * plane];
            std::memset(out, 0, plane);
            for (int zz = std::max(z - 1, 0); zz <= std::min(z + 1, nz - 1); ++zz) {
                const std::size_t r = std::size_t(zz % ringSlices);
                const MaskRuns::Run* runs = sliceRuns[r].data();
                std::uint32_t begin = 0;
                for (int y = 0; y < ny; ++y) {
                    const std::uint32_t end = sliceRowEnds[r][std::size_t(y)];
                    for (std::uint32_t i = begin; i < end; ++i) {
                        const int x0 = std::max(runs[i].begin - 1, 0),
                                  x1 = std::min(runs[i].end + 1, nx);
                        for (int yy = std::max(y - 1, 0); yy <= std::min(y + 1, ny - 1); ++yy) {
                            std::memset(out + std::size_t(yy) * std::size_t(nx) + std::size_t(x0),
                                1, std::size_t(x1 - x0));
                        }
                    }
                    begin = end;
                }
            }
        });
        tbb::parallel_for(std::size_t(0), leaves.size(), [&](std::size_t column) {
            const int x0 = int(column % std::size_t(columnsX)) * kSlab,
                      y0 = int(column / std::size_t(columnsX)) * kSlab;
            Leaf* leaf = nullptr;
            const int xEnd = std::min(x0 + kSlab, nx);
            for (int z = z0; z < z1; ++z) {
                const std::uint8_t* n = &near[std::size_t(z - z0) * plane];
                const float* v = &values[slot(z)];
                for (int y = y0; y < std::min(y0 + kSlab, ny); ++y) {
                    if (!anyNear(n + std::size_t(x0) + std::size_t(y) * std::size_t(nx), xEnd - x0))
                        continue;
                    for (int x = x0; x < xEnd; ++x) {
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

    progress.start(Stage::PREPARE);
    StreamedScan out;
    PreparePlan plan = planPreparation(insideRuns, header.geometry, params);
    insideRuns = {};
    auto acc = grid->getAccessor();
    auto forEachVoxel = [&](const MaskRuns& runs, auto apply) {
        for (std::uint64_t r = 0; r < runs.rowCount(); ++r) {
            const int y = int(r % std::uint64_t(ny)), z = int(r / std::uint64_t(ny));
            for (std::uint64_t i = runs.rowStart[r]; i < runs.rowStart[r + 1]; ++i) {
                for (int x = runs.runs[i].begin; x < runs.runs[i].end; ++x)
                    apply(openvdb::Coord(x, y, z));
            }
        }
    };
    forEachVoxel(plan.removed, [&](const openvdb::Coord& c) { acc.setValueOff(c, minimum); });
    const float filled = float(params.iso);
    forEachVoxel(plan.filled,
        [&](const openvdb::Coord& c) { acc.setValue(c, std::max(acc.getValue(c), filled)); });
    out.report = std::move(plan.report);

    out.scan.indexBox =
        openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(nx - 1, ny - 1, nz - 1));
    out.scan.geometry = header.geometry;
    out.description = opened.description;
    out.readWhole = opened.whole;
    setScanTransform(*grid, header.geometry);
    out.scan.grid = grid;
    return out;
}

}  // namespace vdbmesh
