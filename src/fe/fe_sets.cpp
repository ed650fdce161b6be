#include "vdbmesh/fe/fe_sets.h"

#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"
#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vdbmesh {

void
computeFeSets(const VolumeMesh& mesh, const FeSetsParams& params, FeModel& model)
{
    computeFeSets(mesh, params, boundaryFaces(mesh), model);
}

void
computeFeSets(const VolumeMesh& mesh, const FeSetsParams& params, std::vector<ElementFace> boundary,
    FeModel& model)
{
    const double len = std::sqrt(params.axis[0] * params.axis[0] + params.axis[1] * params.axis[1] +
        params.axis[2] * params.axis[2]);
    if (!(len > 0)) throw ParameterError("fe.axis", "", "{fe.axis} must be a nonzero vector");
    for (int a = 0; a < 3; ++a) model.axis[a] = params.axis[a] / len;

    // Node sets by height along the axis.
    const std::uint64_t n = mesh.nodeCount();
    std::vector<double> h(n);
    double lo = 1e300, hi = -1e300;
    for (std::uint64_t i = 0; i < n; ++i) {
        h[i] = mesh.nodes[3 * i] * model.axis[0] + mesh.nodes[3 * i + 1] * model.axis[1] +
            mesh.nodes[3 * i + 2] * model.axis[2];
        lo = std::min(lo, h[i]);
        hi = std::max(hi, h[i]);
    }
    model.inferiorNodes.clear();
    model.superiorNodes.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
        if (h[i] <= lo + params.bandMm) model.inferiorNodes.push_back(std::uint32_t(i));
        if (h[i] >= hi - params.bandMm) model.superiorNodes.push_back(std::uint32_t(i));
    }

    model.boundaryFaces = std::move(boundary);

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
