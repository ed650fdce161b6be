// Google Benchmark of the mesher alone (no file I/O) on the phantoms of docs/benchmarks.md,
// and of each of its kernels alone (mesher_kernels.h).
// Built only with -DVDBMESH_BENCH=ON; run by scripts/bench.sh, never by the tests.
#include "mesher/mesher_kernels.h"
#include "mesher/slab_order.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/inside_mask.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/vdbmesh.h"

#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <map>

namespace {

using namespace vdbmesh;

const DenseImage&
phantomImage(PhantomShape shape, int n)
{
    static std::map<std::pair<int, int>, DenseImage> cache;
    auto key = std::make_pair(int(shape), n);
    auto it = cache.find(key);
    if (it == cache.end()) {
        PhantomParams p;
        p.shape = shape;
        p.dims = shape == PhantomShape::SPINE ? std::array<int, 3>{n, n, 5 * n / 2}
                                              : std::array<int, 3>{n, n, n};
        p.noise = 40;
        it = cache.emplace(key, makePhantom(p)).first;
    }
    return it->second;
}

const Scan&
phantomScan(PhantomShape shape, int n)
{
    static std::map<std::pair<int, int>, Scan> cache;
    auto key = std::make_pair(int(shape), n);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, denseToScan(phantomImage(shape, n))).first;
    return it->second;
}

void
meshBenchmark(benchmark::State& state, PhantomShape shape, ElementMode mode, int relaxPasses = 0)
{
    const Scan& scan = phantomScan(shape, int(state.range(0)));
    const int threads = int(state.range(1));
    tbb::task_arena arena(threads);
    MeshParams params;
    params.iso = 150;
    params.mode = mode;
    ImproveParams improve;
    improve.relaxPasses = relaxPasses;
    std::uint64_t elements = 0;
    for (auto _ : state) {
        VolumeMesh m;
        arena.execute([&] {
            m = meshScan(scan, params);
            if (relaxPasses > 0) improveMesh(m, scan.geometry, mode, improve);
        });
        elements = m.elementCount();
        benchmark::DoNotOptimize(m.nodes.data());
    }
    state.SetItemsProcessed(std::int64_t(elements) * state.iterations());
    state.counters["elements"] = double(elements);
}

void
BM_VertebraHexTet(benchmark::State& s)
{
    meshBenchmark(s, PhantomShape::VERTEBRA, ElementMode::HEX_TET);
}
void
BM_SpineHexTet(benchmark::State& s)
{
    meshBenchmark(s, PhantomShape::SPINE, ElementMode::HEX_TET);
}
// With the default node relaxation (kDefaultRelaxPasses, vdbmesh.h): the hex split and
// the relaxation's search on top of the mesher.
void
BM_VertebraHexTetRelaxed(benchmark::State& s)
{
    meshBenchmark(s, PhantomShape::VERTEBRA, ElementMode::HEX_TET, kDefaultRelaxPasses);
}
void
BM_VertebraTet(benchmark::State& s)
{
    meshBenchmark(s, PhantomShape::VERTEBRA, ElementMode::TET);
}

// What `vdbmesh mesh --iso 150` runs after the read, with every default (preparation, relaxation,
// FE sets, components, quality), through the library's entry point; no file is written.
void
BM_VertebraPipelineDefaults(benchmark::State& state)
{
    const DenseImage& image = phantomImage(PhantomShape::VERTEBRA, int(state.range(0)));
    PipelineParams params;
    params.prepare.iso = 150;
    params.threads = int(state.range(1));
    std::uint64_t elements = 0;
    for (auto _ : state) {
        const PipelineResult r = meshImage(image, "vertebra", params);
        elements = r.mesh.elementCount();
        benchmark::DoNotOptimize(r.mesh.nodes.data());
    }
    state.SetItemsProcessed(std::int64_t(elements) * state.iterations());
    state.counters["elements"] = double(elements);
}

// Each kernel of the mesher alone, on the hex-tet vertebra at iso 150: what it takes of the
// mesher's time. The kernels before the timed one run once, outside the timing; `kernel`:
// 0 the inside and cell masks, 1 classify (with the id ranges), 2 number (into a mesh
// allocated outside the timing), 3 emit.
void
kernelBenchmark(benchmark::State& state, int kernel)
{
    const Scan& scan = phantomScan(PhantomShape::VERTEBRA, int(state.range(0)));
    tbb::task_arena arena(int(state.range(1)));
    const double iso = 150, sdf = PipelineParams::Mesh{}.sdf;
    const ElementMode mode = ElementMode::HEX_TET;
    const openvdb::FloatTree& tree = scan.grid->tree();
    arena.execute([&] {
        auto inside = buildInsideMask(tree, iso, scan.indexBox);
        const openvdb::MaskTree::Ptr cellMask = buildCellMask(*inside);
        const detail::CellMaskManager cells(*cellMask);
        const detail::LeafPassInput in{tree, cells, iso, Progress{}, nullptr};
        const detail::CaseInfos cases = detail::caseInfos(mode);
        const detail::IdRanges ranges =
            detail::idRanges(detail::classifyCells(in, mode, cases), detail::leafOrigins(cells));
        VolumeMesh mesh = detail::allocateMesh(ranges);
        const auto ids =
            detail::numberNodes(in, *cellMask, sdf, cases, ranges, scan.geometry, mesh);
        for (auto _ : state) {
            switch (kernel) {
                case 0:
                    benchmark::DoNotOptimize(
                        buildCellMask(*buildInsideMask(tree, iso, scan.indexBox)).get());
                    break;
                case 1:
                    benchmark::DoNotOptimize(detail::idRanges(
                        detail::classifyCells(in, mode, cases), detail::leafOrigins(cells))
                                                 .total.tets);
                    break;
                case 2: {
                    state.PauseTiming();
                    VolumeMesh fresh = detail::allocateMesh(ranges);
                    state.ResumeTiming();
                    benchmark::DoNotOptimize(
                        detail::numberNodes(in, *cellMask, sdf, cases, ranges, scan.geometry, fresh)
                            .get());
                    break;
                }
                default:
                    detail::emitElements(in, mode, cases, ranges, *ids, false, mesh);
                    benchmark::DoNotOptimize(mesh.tets.data());
            }
        }
        state.counters["elements"] = double(mesh.elementCount());
    });
}

void
BM_KernelMasks(benchmark::State& s)
{
    kernelBenchmark(s, 0);
}
void
BM_KernelClassify(benchmark::State& s)
{
    kernelBenchmark(s, 1);
}
void
BM_KernelNumber(benchmark::State& s)
{
    kernelBenchmark(s, 2);
}
void
BM_KernelEmit(benchmark::State& s)
{
    kernelBenchmark(s, 3);
}

BENCHMARK(BM_VertebraHexTet)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SpineHexTet)
    ->Args({160, 1})
    ->Args({160, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_VertebraHexTetRelaxed)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_VertebraTet)->Args({256, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VertebraPipelineDefaults)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_KernelMasks)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_KernelClassify)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_KernelNumber)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_KernelEmit)
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
