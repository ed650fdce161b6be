/// @file fuzz_mesher.cpp
/// @brief libFuzzer target: the mesher on small arbitrary volumes with arbitrary isovalue, SDF,
/// mode, spacing, orientation and corner warp. Every mesh must satisfy docs/design.md §6, checked by
/// the tests' independent checker: positive volumes, no duplicate or unused node, conformity
/// (transition faces only in hex-tet), a closed 2-manifold boundary made of edge nodes, volume
/// equal to the enclosed volume; the same arrays with one thread as with two; and the .inp
/// written and read back judged free of error elements by the quality pass.
///
/// Input layout: [mode/flags] [sdf] [iso] [nx] [ny] [nz] then voxel bytes (repeated to fill;
/// values are bytes, so many equal the isovalue exactly, as in integer CT).

#include "fuzz_file.h"

#include "support/mesh_invariants.h"
#include "support/mesh_pipeline.h"

#include "vdbmesh/improve/improve_mesh.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/quality/mesh_quality.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/readback/inp_deck.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/write_mesh.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace vdbmesh;

[[noreturn]] void
fail(const char* what, const std::string& detail)
{
    std::fprintf(stderr, "fuzz_mesher: invariant failed: %s %s\n", what, detail.c_str());
    std::abort();
}

void
checkInvariants(const VolumeMesh& mesh, ElementMode mode)
{
    test::CheckMesh check = test::toCheckMesh(mesh);
    check.surfaceNode.assign(check.nodes.size(), false);
    for (std::uint64_t n = mesh.cornerNodes; n < mesh.cornerNodes + mesh.edgeNodes; ++n)
        check.surfaceNode[n] = true;
    if (mode == ElementMode::VOXEL) check.surfaceNode.assign(check.nodes.size(), true);
    const test::InvariantReport r = test::checkMeshInvariants(check, mode == ElementMode::HEX_TET);
    if (r.nonPositiveElements || r.duplicateNodes || r.unusedNodes || r.duplicateElements)
        fail("element/node", r.firstProblem);
    if (mode == ElementMode::VOXEL) return;
    if (!r.ok()) fail("conformity/boundary", r.firstProblem);
    if (r.transitionFaces != mesh.transitionFaces) fail("transition face count", "");
    if (!(std::abs(r.volume - r.boundaryVolume) <= 1e-9 * (1 + std::abs(r.volume))))
        fail("volume != enclosed volume", "");
}

}  // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 7) return 0;
    const std::uint8_t flags = data[0];
    MeshParams params;
    params.mode = ElementMode(flags % 4);
    params.sdf = data[1] / 255.0;
    params.iso = data[2] + 0.5 * ((flags >> 2) & 1);  // on or between the byte values
    DenseImage image;
    for (int a = 0; a < 3; ++a) image.dims[a] = 1 + data[3 + a] % 7;
    if (flags & 8) image.geometry.spacing = {0.664, 0.664, 1.0};              // the paper's scan
    if (flags & 16) image.geometry.direction = {-1, 0, 0, 0, 1, 0, 0, 0, 1};  // mirrors space
    if (flags & 32) image.geometry.origin = {-120.5, 33.25, -800.0};  // far from 0, as CT is
    ImproveParams improve;
    if (params.mode != ElementMode::VOXEL && (flags & 192))
        improve.warpAlpha = (flags & 128) ? kMaxWarpAlpha : 0.25;
    // Relaxation (with its hex split) when the first voxel byte is odd.
    improve.relaxPasses = params.mode != ElementMode::VOXEL && (data[6] & 1) ? 3 : 0;
    auto meshAndImprove = [&](const Scan& scan) {
        VolumeMesh m = meshScan(scan, params);
        improveMesh(m, scan.geometry, params.mode, improve);
        return m;
    };
    const std::uint8_t* voxels = data + 6;
    const std::size_t voxelBytes = size - 6;
    image.values.resize(image.voxelCount());
    for (std::size_t v = 0; v < image.values.size(); ++v) image.values[v] = voxels[v % voxelBytes];

    const Scan scan = denseToScan(image);
    VolumeMesh mesh;
    try {
        mesh = meshAndImprove(scan);
    } catch (const EmptyMeshError&) {
        // documented: the background (the image minimum) is inside
        if (params.iso > *std::min_element(image.values.begin(), image.values.end()))
            fail("refused a valid isovalue", "");
        return 0;
    }
    checkInvariants(mesh, params.mode);

    {  // thread count must not change a bit
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        const VolumeMesh serial = meshAndImprove(scan);
        if (serial.nodes != mesh.nodes || serial.hexes != mesh.hexes || serial.tets != mesh.tets ||
            serial.pyramids != mesh.pyramids) {
            fail("output depends on the thread count", "");
        }
    }

    if (mesh.elementCount() > 0 && (flags & 64)) {  // written, read back, judged
        const std::string path = fuzz::writeFuzzFile(nullptr, 0, ".inp");
        MeshFileOptions options;
        options.heading = {"fuzz"};
        options.dialect = (flags & 128) ? InpDialect::CALCULIX : InpDialect::ABAQUS;
        writeMesh(path, mesh, options);
        const MeshQuality q = measureMeshQuality(cornerMeshOf(readInpDeck(path)));
        if (q.elements != mesh.elementCount()) fail("element count changed on disk", "");
        if (q.errors) fail("error elements in the written mesh", "");
    }
    return 0;
}
