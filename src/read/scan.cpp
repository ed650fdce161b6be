#include "vdbmesh/read/scan.h"

#include <openvdb/tools/Dense.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace vdbmesh {

Scan
denseToScan(const DenseImage& image)
{
    if (image.values.empty() || image.values.size() != image.voxelCount()) {
        throw std::invalid_argument("image has no voxels or a size that does not match its dims");
    }
    openvdb::initialize();
    // Both passes over the dense image run on the threads: the minimum here, the conversion in
    // copyFromDense (blocks of a leaf each; only the leaves' insertion is serial).
    const float background = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, image.values.size(), std::size_t(1) << 16),
        std::numeric_limits<float>::infinity(),
        [&](const tbb::blocked_range<std::size_t>& r, float least) {
            return std::min(least,
                *std::min_element(image.values.begin() + std::ptrdiff_t(r.begin()),
                    image.values.begin() + std::ptrdiff_t(r.end())));
        },
        [](float a, float b) { return std::min(a, b); });
    Scan scan;
    scan.indexBox = openvdb::CoordBBox(
        openvdb::Coord(0), openvdb::Coord(image.dims[0] - 1, image.dims[1] - 1, image.dims[2] - 1));
    scan.geometry = image.geometry;
    scan.grid = openvdb::FloatGrid::create(background);

    const openvdb::CoordBBox box(
        openvdb::Coord(0), openvdb::Coord(image.dims[0] - 1, image.dims[1] - 1, image.dims[2] - 1));
    openvdb::tools::Dense<const float, openvdb::tools::LayoutXYZ> dense(box, image.values.data());
    // Tolerance 0: every value other than the background is stored exactly.
    openvdb::tools::copyFromDense(dense, *scan.grid, /*tolerance=*/0.0f);

    setScanTransform(*scan.grid, image.geometry);
    return scan;
}

void
setScanTransform(openvdb::FloatGrid& grid, const ScanGeometry& g)
{
    // OpenVDB maps row vectors: world = index * M + t, so M is (direction * spacing)^T.
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m(c, r) = g.direction[3 * r + c] * g.spacing[c];
        m(3, r) = g.origin[r];
    }
    grid.setTransform(openvdb::math::Transform::createLinearTransform(m));
    grid.setName("ct");
    grid.setGridClass(openvdb::GRID_FOG_VOLUME);
}

}  // namespace vdbmesh
