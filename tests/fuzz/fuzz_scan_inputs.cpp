/// @file fuzz_scan_inputs.cpp
/// @brief libFuzzer target: the input paths of `vdbmesh mesh` that are our own code: the raw
/// NIfTI check that runs before ITK, the MetaImage and NRRD checks (each then ITK's reader
/// through readInputImage on what it passes, since a header the check lets through must not
/// crash the load), vdbmesh's own slice readers through streamScan, which must read what the
/// whole read read, voxel for voxel, the DICOM pixel-data walk, the label-names
/// file, and the option parsers (--label, --sdf lists, --mode). Refusals must be InputError or
/// UsageError. The first byte chooses the path (its value modulo 8: the seeds' first bytes are
/// the digits '0' to '6'), or VDBMESH_FUZZ_PATH=N fixes it, for a run given to one format
/// (docs/robustness.md has a run per format).

#include "fuzz_file.h"
#include "read/dicom_pixel_check.h"
#include "read/nifti_raw_check.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/quality/sdf_sweep.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/read/stream_scan.h"
#include "vdbmesh/util/errors.h"

#include <cmath>
#include <cstdlib>

namespace {

// A file the whole read read must stream to the same voxels: every voxel the streamed grid
// stores holds the whole image's value there. (Not the other way: streaming reads some files
// ITK refuses, such as NRRD headers with `spacings` beside `space`.)
void
expectStreamedAgrees(const std::string& path, const vdbmesh::DenseImage& image)
{
    if (image.values.size() != image.voxelCount()) __builtin_trap();
    if (!vdbmesh::canStreamScan(path)) return;
    vdbmesh::PrepareParams params;
    params.iso = image.values[image.values.size() / 2];
    params.minVolumeMm3 = 0;
    vdbmesh::StreamedScan streamed;
    try {
        streamed = vdbmesh::streamScan(path, params);
    } catch (const vdbmesh::InputError&) {
        __builtin_trap();  // read whole, refused in slices
    }
    const auto dims = streamed.scan.indexBox.dim();
    if (dims.x() != image.dims[0] || dims.y() != image.dims[1] || dims.z() != image.dims[2])
        __builtin_trap();
    for (auto v = streamed.scan.grid->cbeginValueOn(); v; ++v) {
        const auto c = v.getCoord();
        if (*v != image.values[image.index(c.x(), c.y(), c.z())]) __builtin_trap();
    }
}

}  // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    vdbmesh::silenceReaderWarnings();  // as the CLI does
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    static const char* const fixedPath = std::getenv("VDBMESH_FUZZ_PATH");
    const int chosen = fixedPath ? std::atoi(fixedPath) % 8 : data[0] % 8;
    try {
        switch (chosen) {
            case 0: {
                const std::string path = vdbmesh::fuzz::writeFuzzFile(data + 1, size - 1, ".nii");
                vdbmesh::detail::checkNiftiRaw(path);
                expectStreamedAgrees(path, vdbmesh::readInputImage(path, {}));
                break;
            }
            case 1: {
                const std::string path = vdbmesh::fuzz::writeFuzzFile(data + 1, size - 1, ".txt");
                const auto names = vdbmesh::readLabelNames(path);
                for (const auto& [label, name] : names) (void)vdbmesh::abaqusSetName(name);
                if (!names.empty()) (void)vdbmesh::parseLabel(names.begin()->second, names);
                break;
            }
            case 2:
                (void)vdbmesh::parseLabel(text, {});
                break;
            case 3: {
                for (double s : vdbmesh::parseSdfList(text)) {
                    if (!(s >= 0 && s <= 1)) __builtin_trap();  // the parser promises [0,1]
                }
                (void)vdbmesh::parseElementMode(text);
                break;
            }
            case 4:    // a MetaImage with its data attached (LOCAL)
            case 5: {  // an NRRD with its data attached
                const std::string path = vdbmesh::fuzz::writeFuzzFile(
                    data + 1, size - 1, chosen == 4 ? ".mha" : ".nrrd");
                expectStreamedAgrees(path, vdbmesh::readInputImage(path, {}));
                break;
            }
            case 6:
            case 7: {  // a DICOM file: vdbmesh's walk to its pixel data (GDCM's parser is GDCM's)
                const std::string path = vdbmesh::fuzz::writeFuzzFile(data + 1, size - 1, ".dcm");
                vdbmesh::detail::checkDicomPixelData(path);
                break;
            }
        }
    } catch (const vdbmesh::InputError&) {
    } catch (const vdbmesh::UsageError&) {}
    return 0;
}
