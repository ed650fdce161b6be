// The pipeline as a library call (vdbmesh.h): the same bytes as the CLI, calls side by side in
// one process, cancellation, and the sweep meshing the field the mesh meshes.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/quality/sdf_sweep.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/vdbmesh.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

namespace vdbmesh::test {
namespace {

std::string
writeVertebra(const TempDir& dir, const std::string& name, std::array<int, 3> dims)
{
    PhantomParams p;
    p.shape = PhantomShape::VERTEBRA;
    p.dims = dims;
    p.noise = 40;
    const std::string path = dir.file(name);
    writeImage(path, makePhantom(p));
    return path;
}

// Only the mesh file itself: no temporary left beside it.
std::vector<std::string>
filesIn(const TempDir& dir)
{
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Pipeline, ExampleEqualsTheCliByteForByte)
{
    TempDir dir;
    const std::string input = writeVertebra(dir, "vertebra.nii.gz", {64, 64, 40});
    for (const std::string ext : {".inp", ".vtu"}) {
        const auto example =
            runCommand(std::string(VDBMESH_MESH_FILE) + " " + input + " example" + ext + " 150",
                dir.path().string());
        ASSERT_EQ(example.exitCode, 0) << example.err;
        const auto cli = runCommand(
            cliPath() + " mesh " + input + " -o cli" + ext + " --iso 150 -q", dir.path().string());
        ASSERT_EQ(cli.exitCode, 0) << cli.err;
        const std::string a = readBytes(dir.file("example" + ext)),
                          b = readBytes(dir.file("cli" + ext));
        EXPECT_GT(a.size(), 10000u);
        EXPECT_TRUE(a == b) << ext << ": the example and the CLI differ (" << a.size() << " vs "
                            << b.size() << " bytes)";
    }
}

TEST(Pipeline, TwoCallsInTwoThreadsGiveTheBytesOfEachAlone)
{
    TempDir dir;
    const std::string input = writeVertebra(dir, "vertebra.nii.gz", {80, 80, 48});
    PipelineParams a, b;
    a.prepare.iso = b.prepare.iso = 150;
    a.threads = 1;
    b.threads = 2;
    b.mesh.mode = ElementMode::TET;
    b.mesh.sdf = 0.5;
    auto run = [&](const PipelineParams& params, const std::string& out) {
        PipelineResult r = meshFile(input, params);
        writeResult(dir.file(out), r, params);
    };
    run(a, "a_alone.inp");
    run(b, "b_alone.inp");
    std::thread ta([&] { run(a, "a_together.inp"); });
    std::thread tb([&] { run(b, "b_together.inp"); });
    ta.join();
    tb.join();
    EXPECT_TRUE(readBytes(dir.file("a_alone.inp")) == readBytes(dir.file("a_together.inp")));
    EXPECT_TRUE(readBytes(dir.file("b_alone.inp")) == readBytes(dir.file("b_together.inp")));
    EXPECT_FALSE(readBytes(dir.file("a_alone.inp")) == readBytes(dir.file("b_alone.inp")))
        << "the two calls must differ to show anything";
}

// Raised as `stage` starts: the call ends with CancelledError within a second, nothing written.
void
expectCancelledAt(Stage stage, const std::string& input, const TempDir& out)
{
    PipelineParams params;
    params.prepare.iso = 150;
    params.output.gridsPath.clear();
    std::atomic<bool> cancel{false};
    std::optional<std::chrono::steady_clock::time_point> raised;
    Progress progress;
    progress.cancel = &cancel;
    progress.onStage = [&](Stage s) {
        if (s == stage && !raised) {
            raised = std::chrono::steady_clock::now();
            cancel = true;
        }
    };
    const std::string path = out.file("cancelled.inp");
    try {
        PipelineResult r = meshFile(input, params, progress);
        writeResult(path, r, params, progress);
        ADD_FAILURE() << stageName(stage) << ": not cancelled";
    } catch (const CancelledError&) {
        ASSERT_TRUE(raised.has_value());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - *raised).count();
        EXPECT_LT(seconds, 1.0) << stageName(stage);
    }
    EXPECT_TRUE(filesIn(out).empty()) << stageName(stage) << ": something was written";
}

TEST(Pipeline, CancelFromTheObserverEndsTheCallWithNoFile)
{
    TempDir dir, out;
    const std::string input = writeVertebra(dir, "vertebra.nii.gz", {96, 96, 64});
    for (Stage s : {Stage::READ, Stage::PREPARE, Stage::CLASSIFY, Stage::EMIT, Stage::RELAX,
             Stage::QUALITY, Stage::WRITE, Stage::INPUT_HASH}) {
        expectCancelledAt(s, input, out);
    }
}

// A raise from another thread while the mesher's passes run.
TEST(Pipeline, CancelFromAnotherThreadStopsTheMesher)
{
    TempDir dir;
    const std::string input = writeVertebra(dir, "vertebra.nii.gz", {96, 96, 64});
    PipelineParams params;
    params.prepare.iso = 150;
    std::atomic<bool> cancel{false}, meshing{false};
    Progress progress;
    progress.cancel = &cancel;
    progress.onStage = [&](Stage s) {
        if (s == Stage::CLASSIFY) meshing = true;
    };
    std::chrono::steady_clock::time_point raised;
    std::thread canceller([&] {
        while (!meshing) std::this_thread::yield();
        raised = std::chrono::steady_clock::now();
        cancel = true;
    });
    EXPECT_THROW(meshFile(input, params, progress), CancelledError);
    canceller.join();
    EXPECT_LT(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - raised).count(), 1.0);
}

TEST(Pipeline, SweepMeshesTheFieldMeshMeshes)
{
    // A ball with loose specks smaller than the default minimum volume (20 mm^3): mesh drops
    // them, and so must the sweep's SDF-1 row.
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {48, 48, 48};
    p.spacing = {{1.0, 1.0, 1.0}};
    DenseImage image = makePhantom(p);
    for (int k : {3, 40}) {
        for (int i = 2; i < 4; ++i)
            for (int j = 2; j < 4; ++j) image.values[image.index(i, j, k)] = 1000;
    }
    TempDir dir;
    const std::string input = dir.file("specks.nii.gz");
    writeImage(input, image);
    PipelineParams params;
    params.prepare.iso = 500;
    const PipelineResult meshed = meshFile(input, params);
    ASSERT_GT(meshed.preparation.removedComponents, 0u)
        << "the specks must be dropped to show anything";
    auto sdfOne = [&](const PipelineParams& q) {
        for (const auto& row : sweepFile(input, q, {0.5, 1.0})) {
            if (row.sdf == 1.0) return row.elements;
        }
        ADD_FAILURE() << "no SDF-1 row";
        return std::uint64_t(0);
    };
    EXPECT_EQ(sdfOne(params), meshed.mesh.elementCount());
    PipelineParams keepAll = params;
    keepAll.prepare.minVolumeMm3 = 0;
    EXPECT_EQ(sdfOne(keepAll), meshFile(input, keepAll).mesh.elementCount());
    EXPECT_GT(sdfOne(keepAll), sdfOne(params));
}

TEST(Pipeline, ParametersAreCheckedBeforeAnyWork)
{
    PipelineParams p;
    EXPECT_NO_THROW(checkParams(p));
    auto refused = [](auto change) {
        PipelineParams q;
        change(q);
        EXPECT_THROW(checkParams(q), UsageError);
        EXPECT_THROW(meshFile("/nonexistent/scan.nii.gz", q), UsageError)
            << "checked before the read";
    };
    refused([](PipelineParams& q) { q.mesh.sdf = 1.5; });
    refused([](PipelineParams& q) { q.mesh.order = 3; });
    refused([](PipelineParams& q) { q.improve.warpAlpha = 0.6; });
    refused([](PipelineParams& q) { q.improve.relaxPasses = 11; });
    refused([](PipelineParams& q) { q.improve.relaxShift = -1; });
    refused([](PipelineParams& q) { q.threads = -1; });
    refused([](PipelineParams& q) { q.fe.loadCase = LoadCase::COMPRESSION; });
    refused([](PipelineParams& q) {  // issue 26, item 5: a deck without its magnitude
        q.fe.material = {{10000, 0.3}};
        q.fe.loadCase = LoadCase::COMPRESSION;
    });
    refused([](PipelineParams& q) {
        q.fe.material = {{10000, 0.3}};
        q.fe.loadCase = LoadCase::TORSION;
    });
    refused([](PipelineParams& q) {  // an ABAQUS deck has no CalculiX solver line
        q.fe.material = {{10000, 0.3}};
        q.fe.loadCase = LoadCase::COMPRESSION;
        q.fe.displacementMm = 0.1;
        q.fe.solver = CcxSolver::ITERATIVE_SCALING;
    });
    EXPECT_THROW(meshFile("/nonexistent/scan.nii.gz", p), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
