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
    computeFeSets(wholeMeshBlocks(mesh), params, boundaryFaces(mesh), model);
}

void
computeFeSets(const MeshBlocks& mesh, const FeSetsParams& params, std::vector<ElementFace> boundary,
    FeModel& model)
{
    const double len = std::sqrt(params.axis[0] * params.axis[0] + params.axis[1] * params.axis[1] +
        params.axis[2] * params.axis[2]);
    if (!(len > 0)) throw ParameterError("fe.axis", "", "{fe.axis} must be a nonzero vector");
    for (int a = 0; a < 3; ++a) model.axis[a] = params.axis[a] / len;

    // Node sets by height along the axis: the extent first, then the nodes near its ends (the
    // heights computed again alike rather than held, 8 bytes a node).
    const auto height = [&](const std::vector<double>& xyz, std::size_t i) {
        return xyz[3 * i] * model.axis[0] + xyz[3 * i + 1] * model.axis[1] +
            xyz[3 * i + 2] * model.axis[2];
    };
    double lo = 1e300, hi = -1e300;
    mesh.forEachNodes([&](std::uint64_t, const std::vector<double>& xyz) {
        for (std::size_t i = 0; i < xyz.size() / 3; ++i) {
            lo = std::min(lo, height(xyz, i));
            hi = std::max(hi, height(xyz, i));
        }
    });
    model.inferiorNodes.clear();
    model.superiorNodes.clear();
    mesh.forEachNodes([&](std::uint64_t first, const std::vector<double>& xyz) {
        for (std::size_t i = 0; i < xyz.size() / 3; ++i) {
            const double h = height(xyz, i);
            if (h <= lo + params.bandMm) model.inferiorNodes.push_back(std::uint32_t(first + i));
            if (h >= hi - params.bandMm) model.superiorNodes.push_back(std::uint32_t(first + i));
        }
    });

    model.boundaryFaces = std::move(boundary);

    // The end surfaces: boundary faces whose nodes all lie in the end node sets. The faces are
    // in element order, hexes then tets, as the blocks come.
    std::vector<std::uint8_t> end(mesh.nodes, 0);
    for (auto v : model.inferiorNodes) end[v] |= 1;
    for (auto v : model.superiorNodes) end[v] |= 2;
    model.inferiorFaces.clear();
    model.superiorFaces.clear();
    std::size_t next = 0;
    const std::vector<ElementFace>& faces = model.boundaryFaces;
    for (int kind = 0; kind < 2; ++kind) {
        const std::uint64_t kindStart = kind == 0 ? 0 : mesh.elements.hexes;
        mesh.forEachElements(kind, [&](std::uint64_t first, const std::vector<std::uint32_t>& ids) {
            const int n = kind == 0 ? 4 : 3;
            const std::uint64_t begin = kindStart + first,
                                endElement = begin + ids.size() / std::size_t(kCornersOfKind[kind]);
            for (; next < faces.size() && faces[next].element < endElement; ++next) {
                const ElementFace& f = faces[next];
                const std::uint32_t* element =
                    &ids[std::size_t(kCornersOfKind[kind]) * (f.element - begin)];
                std::uint8_t all = 3;
                for (int i = 0; i < n; ++i) {
                    all &= end[element[kind == 0 ? kHexFaceNodes[f.face - 1][i]
                                                 : kTetFaceNodes[f.face - 1][i]]];
                }
                if (all & 1) model.inferiorFaces.push_back(f);
                if (all & 2) model.superiorFaces.push_back(f);
            }
        });
    }
}

}  // namespace vdbmesh
