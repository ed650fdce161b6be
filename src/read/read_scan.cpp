#include "vdbmesh/read/read_scan.h"

#include "vdbmesh/read/dicom_series.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/errors.h"

#include "write/vdb_file.h"

#include <openvdb/io/File.h>

#include <cmath>
#include <filesystem>

namespace vdbmesh {

namespace {

constexpr const char* kIndexMinKey = "vdbmesh_index_min";
constexpr const char* kIndexMaxKey = "vdbmesh_index_max";

// The geometry of a linear OpenVDB transform: world = index * M + t (row vectors), so
// direction * diag(spacing) = M^T. Shear cannot be expressed as ITK geometry: refused.
ScanGeometry
geometryOfTransform(const std::string& path, const openvdb::math::Transform& xform)
{
    if (!xform.isLinear())
        throw InputError(path + ": the grid's transform is not linear (frustum?)");
    const openvdb::math::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
    ScanGeometry g;
    for (int c = 0; c < 3; ++c) {
        g.spacing[c] = std::sqrt(m(c, 0) * m(c, 0) + m(c, 1) * m(c, 1) + m(c, 2) * m(c, 2));
        if (!(g.spacing[c] > 0)) throw InputError(path + ": the grid's transform has a zero scale");
        for (int r = 0; r < 3; ++r) g.direction[3 * r + c] = m(c, r) / g.spacing[c];
        g.origin[c] = m(3, c);
    }
    for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
            double dot = 0;
            for (int r = 0; r < 3; ++r) dot += g.direction[3 * r + a] * g.direction[3 * r + b];
            if (std::abs(dot) > 1e-6)
                throw InputError(path + ": the grid's transform has shear; not supported");
        }
    }
    return g;
}

Scan
readVdb(const std::string& path)
{
    openvdb::initialize();
    openvdb::GridPtrVecPtr grids;
    try {
        openvdb::io::File file(path);
        file.open(/*delayLoad=*/false);
        grids = file.getGrids();
        file.close();
    } catch (const std::exception& e) {
        throw InputError(path + ": not a readable OpenVDB file (" + e.what() + ")");
    }
    for (const auto& base : *grids) {
        auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
        if (!grid) continue;
        Scan scan;
        scan.grid = grid;
        scan.geometry = geometryOfTransform(path, grid->transform());
        // The region the grid covers: its leaves and every tile that is not background.
        openvdb::CoordBBox box;
        grid->tree().evalLeafBoundingBox(box);
        auto tile = grid->tree().cbeginValueAll();
        tile.setMaxDepth(openvdb::FloatTree::ValueAllCIter::LEAF_DEPTH - 1);
        for (; tile; ++tile) {
            if (*tile == grid->background()) continue;
            openvdb::CoordBBox t;
            tile.getBoundingBox(t);
            box.expand(t);
        }
        if (box.empty()) throw InputError(path + ": grid '" + grid->getName() + "' is empty");
        scan.indexBox = box;
        // A grid vdbmesh wrote remembers the image's index box.
        const auto lo = grid->getMetadata<openvdb::Vec3IMetadata>(kIndexMinKey);
        const auto hi = grid->getMetadata<openvdb::Vec3IMetadata>(kIndexMaxKey);
        if (lo && hi)
            scan.indexBox =
                openvdb::CoordBBox(openvdb::Coord(lo->value()), openvdb::Coord(hi->value()));
        for (auto it = grid->tree().cbeginValueAll(); it; ++it) {
            if (!std::isfinite(*it))
                throw InputError(
                    path + ": grid '" + grid->getName() + "' has NaN or infinite values");
        }
        return scan;
    }
    throw InputError(path + ": has no float grid");
}

}  // namespace

std::string
describeImageFile(const std::string& geometryNote)
{
    return geometryNote.empty() ? "image file" : "image file; " + geometryNote;
}

std::string
describeDicomSeries(const std::string& chosenUid, bool resampled)
{
    return "DICOM series " + chosenUid + (resampled ? ", resampled" : "");
}

bool
isVdbPath(const std::string& path)
{
    return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vdb") == 0;
}

DenseImage
readInputImage(const std::string& path, const ReadOptions& options, std::string* description)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        std::string uid;
        DenseImage image = readDicomSeries(path, options.seriesUid, options.resampleSlices, &uid);
        checkFiniteValues(path, image);
        if (description) *description = describeDicomSeries(uid, options.resampleSlices);
        return image;
    }
    if (!options.seriesUid.empty() || options.resampleSlices) {
        throw ParameterError("read.series", "",
            "{read.series} and {read.resampleSlices} need a DICOM directory, not " + path);
    }
    std::string geometryNote;
    DenseImage image = readImage(path, &geometryNote);
    if (description) *description = describeImageFile(geometryNote);
    return image;
}

Scan
readScan(const std::string& path, const ReadOptions& options, std::string* description)
{
    std::error_code ec;
    if (isVdbPath(path) && !std::filesystem::is_directory(path, ec)) {
        if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
        if (description) *description = "OpenVDB grid";
        return readVdb(path);
    }
    return denseToScan(readInputImage(path, options, description));
}

void
writeVdb(const std::string& path, const Scan& scan)
{
    openvdb::initialize();
    auto grid = scan.grid->deepCopy();
    grid->insertMeta(kIndexMinKey, openvdb::Vec3IMetadata(scan.indexBox.min().asVec3i()));
    grid->insertMeta(kIndexMaxKey, openvdb::Vec3IMetadata(scan.indexBox.max().asVec3i()));
    detail::writeVdbFile(path, openvdb::GridPtrVec{grid});
}

}  // namespace vdbmesh
