// Reading the scan and preparing the field the mesher meshes (vdbmesh.h's read and prepare
// stages).
#include "pipeline/pipeline_stages.h"

#include "vdbmesh/prepare/image_filters.h"
#include "vdbmesh/prepare/label_map.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/read/hounsfield.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/read/stream_scan.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace vdbmesh::detail {

namespace {

PrepareParams
cleanUpParams(const PipelineParams::Prepare& prepare, double iso)
{
    PrepareParams out = prepare;
    out.iso = iso;
    return out;
}

// A scan meshed with no step that needs the whole image (resampling, smoothing, labels,
// hysteresis, morphology, HU materials, the grids, which write the scan as read) is read slice
// by slice (stream_scan.h): a DICOM series, or a NIfTI, MetaImage or NRRD file that vdbmesh's
// own readers convert.
bool
streamsInput(const std::string& path, const PipelineParams& params)
{
    const auto& p = params.prepare;
    std::error_code ec;
    return params.read.streaming && params.output.gridsPath.empty() && !p.roiIndex && !p.roiMm &&
        !p.voxelSizeMm && p.smoothSigmaMm <= 0 && p.labelsFile.empty() &&
        std::isnan(p.hysteresisLow) && p.closeVoxels <= 0 && p.openVoxels <= 0 &&
        !params.fe.boneMaterials && !params.read.resampleSlices &&
        (params.read.series.empty() || std::filesystem::is_directory(path, ec)) &&
        canStreamScan(path);
}

void
noteScan(const Scan& scan, PipelineResult& result)
{
    const auto dims = scan.indexBox.dim();
    result.dims = {dims.x(), dims.y(), dims.z()};
    result.geometry = scan.geometry;
    result.minimum = scan.grid->background();
}

// The chosen labels (all nonzero ones when none is chosen), each checked to occur on the grid.
std::vector<std::int32_t>
chooseLabels(const std::vector<std::int32_t>& gridLabels, const PipelineParams::Prepare& prepare,
    const std::map<std::int32_t, std::string>& names)
{
    std::vector<std::int32_t> chosen;
    for (const auto& text : prepare.labels) chosen.push_back(parseLabel(text, names));
    std::map<std::int32_t, std::uint64_t> present;
    for (auto l : gridLabels) {
        if (l != 0) ++present[l];
    }
    if (chosen.empty()) {
        for (const auto& [l, n] : present) chosen.push_back(l);
    }
    if (chosen.empty())
        throw InputError(prepare.labelsFile + ": no nonzero label inside the scan's region");
    for (auto l : chosen) {
        if (!present.count(l)) {
            std::string list;
            for (const auto& [p, n] : present)
                list += (list.empty() ? "" : ",") + std::to_string(p);
            throw InputError(prepare.labelsFile + ": label " + std::to_string(l) +
                " does not occur in the scan's region (present: " + list + ")");
        }
    }
    return chosen;
}

}  // namespace

Field
readField(const std::string& path, const PipelineParams& params, const Progress& progress,
    PipelineResult& result)
{
    const auto& prepare = params.prepare;
    progress.start(Stage::READ);
    ReadOptions load;
    load.seriesUid = params.read.series;
    load.resampleSlices = params.read.resampleSlices;
    result.inputPath = path;
    result.meshedIso = prepare.iso;
    Field field;
    if (isVdbPath(path)) {
        // A grid is meshed as it is: checkInputParams() refused the preparation's parameters.
        field.scan = readScan(path, load, &result.inputDescription);
    } else if (streamsInput(path, params)) {
        // Slice by slice into the grid, cleaned up there: the same mesh without the dense image.
        StreamedScan streamed =
            streamScan(path, cleanUpParams(prepare, prepare.iso), progress, load);
        field.scan = std::move(streamed.scan);
        result.preparation = std::move(streamed.report);
        result.prepared = true;
        result.preparedIso = prepare.iso;
        result.inputDescription = std::move(streamed.description);
    } else {
        DenseImage image = readInputImage(path, load, &result.inputDescription);
        return prepareImage(std::move(image), params, progress, result);
    }
    noteScan(field.scan, result);
    return field;
}

Field
prepareImage(DenseImage image, const PipelineParams& params, const Progress& progress,
    PipelineResult& result)
{
    const auto& prepare = params.prepare;
    Field field;
    double iso = prepare.iso;
    if (prepare.roiIndex || prepare.roiMm) {
        progress.start(Stage::ROI);
        std::array<int, 3> lo, hi;
        if (prepare.roiIndex) {
            const auto& b = *prepare.roiIndex;
            lo = {b[0], b[1], b[2]};
            hi = {b[3], b[4], b[5]};
        } else {
            const auto& b = *prepare.roiMm;
            worldBoxToIndexBox(image, {b[0], b[1], b[2]}, {b[3], b[4], b[5]}, lo, hi);
        }
        image = cropImage(image, lo, hi);
        result.roiBox = std::array<std::array<int, 3>, 2>{lo, hi};
        result.roiDims = image.dims;
    }
    if (prepare.voxelSizeMm) {
        progress.start(Stage::RESAMPLE);
        image = resampleImage(image, *prepare.voxelSizeMm);
        result.resampledDims = image.dims;
    }
    if (params.fe.boneMaterials) {
        // The calibration is per HU: other values would give every element one material.
        if (!params.fe.bone.calibrationGiven) {
            const HounsfieldVerdict hu = classifyHounsfield(image.values);
            if (!hu.hounsfield)
                throw ParameterError("fe.boneMaterials", "",
                    result.inputPath + ": {fe.boneMaterials} needs HU, and these values are " +
                        hu.reason + " (give their density calibration with " +
                        "{fe.bone.densityIntercept})");
        }
        field.ctImage = image;  // HU for materials, before smoothing and masks
    }
    if (prepare.smoothSigmaMm > 0) {
        progress.start(Stage::SMOOTH);
        image = smoothImage(image, prepare.smoothSigmaMm);
    }
    if (!prepare.labelsFile.empty()) {
        // The chosen labels, resampled onto the scan's grid, meshed as one body at the zero
        // level of their smooth signed distance.
        progress.start(Stage::LABELS);
        const DenseImage labelImage = readImage(prepare.labelsFile);
        field.gridLabels = labelsOnGrid(labelImage, image);
        result.chosenLabels = chooseLabels(field.gridLabels, prepare, result.labelNames);
        std::vector<std::uint8_t> mask(field.gridLabels.size());
        for (std::size_t i = 0; i < mask.size(); ++i) {
            mask[i] = std::find(result.chosenLabels.begin(), result.chosenLabels.end(),
                          field.gridLabels[i]) != result.chosenLabels.end();
        }
        field.labelGrid = image;
        field.labelGrid.values.clear();
        image = signedDistanceOfMask(image, mask);
        iso = 0.0;
    }
    // The analysis always runs on dense input (it is cheap and the report lists what it
    // finds); it changes the field only where a parameter asks for it.
    progress.start(Stage::PREPARE);
    result.preparation = prepareField(image, cleanUpParams(prepare, iso));
    result.prepared = true;
    result.preparedIso = iso;
    if (prepare.closeVoxels > 0 || prepare.openVoxels > 0) {
        // Morphology makes a mask; a mask is meshed through its smooth signed distance.
        progress.start(Stage::MORPHOLOGY);
        std::vector<std::uint8_t> mask(image.values.size());
        for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = double(image.values[i]) >= iso;
        if (prepare.closeVoxels > 0) mask = closeOrOpenMask(image, mask, prepare.closeVoxels);
        if (prepare.openVoxels > 0) mask = closeOrOpenMask(image, mask, -prepare.openVoxels);
        image = signedDistanceOfMask(image, mask);
        iso = 0.0;
    }
    result.meshedIso = iso;
    progress.start(Stage::GRID);
    field.scan = denseToScan(image);
    noteScan(field.scan, result);
    return field;
}

}  // namespace vdbmesh::detail
