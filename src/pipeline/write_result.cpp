// Writing a pipeline's mesh (vdbmesh.h): the heading that records what made it (the tool, the
// input's digest, the parameter record and the job's digest), the FE model; the input's digest
// may still be running when the write starts.
#include "vdbmesh/vdbmesh.h"

#include "vdbmesh/pipeline/parameter_record.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/write/write_mesh.h"
#include "write/write_mesh_parts.h"

namespace vdbmesh {

std::vector<std::string>
headingLines(const PipelineResult& result, const PipelineParams& params, const std::string& digest,
    const std::string& job)
{
    std::vector<std::string> lines{
        "vdbmesh " VDBMESH_VERSION,
        "input: " + result.inputPath + " (" + result.inputDescription + ")" +
            (digest.empty() ? "" : " sha256 " + digest),
    };
    for (auto& line : recordLines(meshParameterRecord(params))) lines.push_back(std::move(line));
    if (!job.empty()) lines.push_back("job: " + job);
    return lines;
}

void
writeResult(const std::string& path, PipelineResult& result, const PipelineParams& params,
    const Progress& progress)
{
    checkOutputParams(path, params);
    // .inp and .vtu keep the heading whole: their digests are written into it last, so that
    // what is left of the hash overlaps the write. Other formats wait for it here.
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
    const nlohmann::json record = meshParameterRecord(params);
    if (digestLast) {
        file.heading = headingLines(result, params, kLateTextPlaceholder, kLateTextPlaceholder);
        file.lateText = [&] {
            progress.start(Stage::INPUT_HASH);  // the wait, and the rename after it
            const std::string input = result.inputDigest.get();
            return input + jobDigest(input, record);
        };
    } else {
        file.heading = headingLines(
            result, params, digest, digest.empty() ? std::string() : jobDigest(digest, record));
    }
    if (!result.meshParts) {
        writeMesh(path, result.mesh, file);
    } else if (detail::writesFromParts(path, file)) {
        detail::writeMeshParts(path, *result.meshParts, file);
    } else {
        // The other writers take the whole mesh.
        assembleMesh(result);
        writeMesh(path, result.mesh, file);
    }
}

}  // namespace vdbmesh
