#include "vdbmesh/fe_model.h"

#include "vdbmesh/element_faces.h"
#include "vdbmesh/errors.h"

#include <algorithm>
#include <cmath>

namespace vdbmesh {

namespace {

struct FaceRecord
{
    std::array<std::uint32_t, 4> key;
    ElementFace face;
};

}  // namespace

void
computeFeSets(const VolumeMesh& mesh, const FeSetsParams& params, FeModel& model)
{
    const double len = std::sqrt(params.axis[0] * params.axis[0] + params.axis[1] * params.axis[1] + params.axis[2] * params.axis[2]);
    if (!(len > 0)) throw UsageError("--axis must be a nonzero vector");
    for (int a = 0; a < 3; ++a) model.axis[a] = params.axis[a] / len;

    // Node sets by height along the axis.
    const std::uint64_t n = mesh.nodeCount();
    std::vector<double> h(n);
    double lo = 1e300, hi = -1e300;
    for (std::uint64_t i = 0; i < n; ++i) {
        h[i] = mesh.nodes[3 * i] * model.axis[0] + mesh.nodes[3 * i + 1] * model.axis[1] + mesh.nodes[3 * i + 2] * model.axis[2];
        lo = std::min(lo, h[i]);
        hi = std::max(hi, h[i]);
    }
    model.inferiorNodes.clear();
    model.superiorNodes.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
        if (h[i] <= lo + params.bandMm) model.inferiorNodes.push_back(std::uint32_t(i));
        if (h[i] >= hi - params.bandMm) model.superiorNodes.push_back(std::uint32_t(i));
    }

    // Boundary faces: sort every face by its node set; a face of one element whose nodes are
    // all edge nodes is boundary (in voxel mode, whose nodes are all lattice nodes, any face of
    // one element is). Pyramid faces always touch a lattice node, so they never are.
    std::vector<FaceRecord> records;
    records.reserve(4 * mesh.tetCount() + 6 * mesh.hexCount());
    auto add = [&](std::uint64_t element, int faces) {
        for (int f = 1; f <= faces; ++f) {
            FaceRecord r{{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {std::uint32_t(element), std::uint8_t(f)}};
            faceCorners(mesh, element, f, r.key);
            std::sort(r.key.begin(), r.key.end());
            records.push_back(r);
        }
    };
    for (std::uint64_t e = 0; e < mesh.hexCount(); ++e) add(e, 6);
    for (std::uint64_t e = 0; e < mesh.tetCount(); ++e) add(mesh.hexCount() + e, 4);
    std::sort(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) {
        return a.key != b.key ? a.key < b.key : a.face.element < b.face.element;
    });
    const bool voxelMesh = mesh.edgeNodes == 0;
    const std::uint64_t firstEdge = mesh.cornerNodes, endEdge = mesh.cornerNodes + mesh.edgeNodes;
    model.boundaryFaces.clear();
    for (std::size_t i = 0; i < records.size();) {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].key == records[i].key) ++j;
        if (j - i == 1) {
            bool surface = true;
            for (auto v : records[i].key) {
                if (v != 0xffffffffu && !voxelMesh) surface = surface && v >= firstEdge && v < endEdge;
            }
            if (surface) model.boundaryFaces.push_back(records[i].face);
        }
        i = j;
    }
    std::sort(model.boundaryFaces.begin(), model.boundaryFaces.end(),
        [](const ElementFace& a, const ElementFace& b) { return a.element != b.element ? a.element < b.element : a.face < b.face; });

    // The end surfaces: boundary faces whose nodes all lie in the end node sets.
    std::vector<std::uint8_t> end(n, 0);
    for (auto v : model.inferiorNodes) end[v] |= 1;
    for (auto v : model.superiorNodes) end[v] |= 2;
    model.inferiorFaces.clear();
    model.superiorFaces.clear();
    for (const auto& f : model.boundaryFaces) {
        std::array<std::uint32_t, 4> corners;
        const int n = faceCorners(mesh, f.element, f.face, corners);
        std::uint8_t all = 3;
        for (int i = 0; i < n; ++i) all &= end[corners[i]];
        if (all & 1) model.inferiorFaces.push_back(f);
        if (all & 2) model.superiorFaces.push_back(f);
    }
}

}  // namespace vdbmesh
