// vdbmesh.h's entry points: the pipeline's stages in the order they run.
#include "pipeline/pipeline_stages.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/quality/sdf_sweep.h"
#include "vdbmesh/util/file_hash.h"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <future>

namespace vdbmesh {

namespace {

// Every stage runs in an arena of the call's own: its thread count holds for this call only,
// so two calls in one process can run side by side with their own counts.
template<typename ReadField>
PipelineResult
runStages(const PipelineParams& params, const Progress& progress, ReadField&& read)
{
    PipelineResult result;
    result.threads = params.threads > 0 ? params.threads : tbb::info::default_concurrency();
    if (!params.prepare.labelNamesFile.empty())
        result.labelNames = readLabelNames(params.prepare.labelNamesFile);
    tbb::task_arena arena(result.threads);
    arena.execute([&] {
        detail::Field field = read(result);
        detail::meshField(field, params, progress, result);
        detail::buildFeModel(field, params, progress, result);
        field = detail::Field{};  // the summary reads the mesh alone
        detail::inspectMesh(params, progress, result);
    });
    return result;
}

}  // namespace

PipelineResult
meshFile(const std::string& path, const PipelineParams& params, const Progress& progress)
{
    checkParams(params);
    checkInputParams(path, params);
    // The provenance hash reads the whole input once more, on its own thread. SHA-256 is
    // serial and takes a core for 0.6 s a GB, longer than the streamed read of the same scan,
    // so it is waited for only when the heading is written: the stages run beside it meanwhile.
    std::shared_future<std::string> digest =
        std::async(std::launch::async, [path] { return sha256File(path); }).share();
    try {
        PipelineResult result = runStages(params, progress,
            [&](PipelineResult& r) { return detail::readField(path, params, progress, r); });
        result.inputDigest = std::move(digest);
        return result;
    } catch (EmptyResultError& e) {
        e.partial->inputDigest = digest;
        throw;
    }
}

PipelineResult
meshImage(DenseImage image, const std::string& name, const PipelineParams& params,
    const Progress& progress)
{
    checkParams(params);
    return runStages(params, progress, [&](PipelineResult& r) {
        r.inputPath = name;
        r.inputDescription = "image in memory";
        return detail::prepareImage(std::move(image), params, progress, r);
    });
}

std::vector<SweepRow>
sweepFile(const std::string& path, const PipelineParams& params, const std::vector<double>& sdfs,
    const Progress& progress, std::string* description)
{
    checkParams(params);
    checkInputParams(path, params);
    std::vector<SweepRow> rows;
    tbb::task_arena arena(params.threads > 0 ? params.threads : tbb::info::default_concurrency());
    arena.execute([&] {
        PipelineResult result;
        if (!params.prepare.labelNamesFile.empty())
            result.labelNames = readLabelNames(params.prepare.labelNamesFile);
        const detail::Field field = detail::readField(path, params, progress, result);
        if (description) *description = result.inputDescription;
        MeshParams mesher = mesherParams(params, result.meshedIso);
        mesher.progress = progress;
        rows = sweepSdf(field.scan, mesher, params.improve, sdfs);
    });
    return rows;
}

}  // namespace vdbmesh
