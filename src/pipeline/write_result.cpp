// Writing a pipeline's mesh (vdbmesh.h): the heading that records what made it, the FE model,
// and the input's digest, which may still be running when the write starts.
#include "vdbmesh/vdbmesh.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/write/write_mesh.h"

#include <sstream>

namespace vdbmesh {

namespace {

std::string
formatNumber(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string
labelText(const PipelineParams::Prepare& prepare)
{
    if (prepare.labelsFile.empty()) return "";
    std::string s = " labels=" + prepare.labelsFile + " label=";
    for (std::size_t i = 0; i < prepare.labels.size(); ++i) s += (i ? "," : "") + prepare.labels[i];
    return s + (prepare.labels.empty() ? "all" : "");
}

std::string
seedText(const std::vector<std::array<double, 3>>& seeds)
{
    std::string s;
    for (const auto& p : seeds)
        s += " seed=" + formatNumber(p[0]) + "," + formatNumber(p[1]) + "," + formatNumber(p[2]);
    return s;
}

}  // namespace

std::vector<std::string>
headingLines(const PipelineResult& result, const PipelineParams& params, const std::string& digest)
{
    const auto& prepare = params.prepare;
    const int relax = params.improve.passes(params.mesh.mode);
    return {
        "vdbmesh " VDBMESH_VERSION,
        "input: " + result.inputPath + " (" + result.inputDescription + ")" +
            (digest.empty() ? "" : " sha256 " + digest),
        "options: iso=" + formatNumber(prepare.iso) + " sdf=" + formatNumber(params.mesh.sdf) +
            (params.improve.warpAlpha > 0 ? " warp=" + formatNumber(params.improve.warpAlpha)
                                          : "") +
            (relax > 0 ? " relax=" + std::to_string(relax) +
                        " relax-shift=" + formatNumber(params.improve.relaxShift)
                       : "") +
            " mode=" + elementModeName(params.mesh.mode) +
            (params.mesh.order == 2 ? " order=2" : "") +
            " dialect=" + inpDialectName(params.output.dialect) +
            " space=" + (params.output.ras ? "RAS" : "LPS") +
            " largest=" + (prepare.keepLargest ? "yes" : "no") +
            " min-volume=" + formatNumber(prepare.minVolumeMm3) + " fill-cavities=" +
            (prepare.fillCavities ? "yes" : "no") + seedText(prepare.seeds) + labelText(prepare),
    };
}

void
writeResult(const std::string& path, PipelineResult& result, const PipelineParams& params,
    const Progress& progress)
{
    // .inp and .vtu keep the heading whole: their digest is written into it last, so that what
    // is left of the hash overlaps the write. Other formats wait for it here.
    const bool hasDigest = result.inputDigest.valid();
    const bool digestLast = hasDigest && takesLateText(path);
    std::string digest;
    if (hasDigest && !digestLast) {
        progress.start(Stage::INPUT_HASH);
        digest = result.inputDigest.get();
    }
    progress.start(Stage::WRITE);
    MeshFileOptions file;
    file.dialect = params.output.dialect;
    file.compress = params.output.compress;
    file.model = &result.model;
    file.labelSetNames = labelSetNames(result.labelNames);
    file.heading = headingLines(result, params, digestLast ? kLateTextPlaceholder : digest);
    if (digestLast) {
        file.lateText = [&] {
            progress.start(Stage::INPUT_HASH);  // the wait, and the rename after it
            return result.inputDigest.get();
        };
    }
    writeMesh(path, result.mesh, file);
}

}  // namespace vdbmesh
