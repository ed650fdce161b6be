#include "vdbmesh/boundary_faces.h"

#include "vdbmesh/element_faces.h"

#include <algorithm>

namespace vdbmesh {

namespace {

struct FaceRecord
{
    std::array<std::uint32_t, 4> key;
    ElementFace face;
};

}  // namespace

std::vector<ElementFace>
boundaryFaces(const VolumeMesh& mesh)
{
    // Sort every face by its node set; a key that occurs once is a face of one element.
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
    std::vector<ElementFace> faces;
    for (std::size_t i = 0; i < records.size();) {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].key == records[i].key) ++j;
        if (j - i == 1) {
            bool surface = true;
            for (auto v : records[i].key) {
                if (v != 0xffffffffu && !voxelMesh) surface = surface && v >= firstEdge && v < endEdge;
            }
            if (surface) faces.push_back(records[i].face);
        }
        i = j;
    }
    std::sort(faces.begin(), faces.end(),
        [](const ElementFace& a, const ElementFace& b) { return a.element != b.element ? a.element < b.element : a.face < b.face; });
    return faces;
}

int
outwardFaceCorners(const VolumeMesh& mesh, const ElementFace& face, std::array<std::uint32_t, 4>& out)
{
    const int n = faceCorners(mesh, face.element, face.face, out);
    const bool hex = face.element < mesh.hexCount();
    const std::uint32_t* element = hex ? &mesh.hexes[8 * std::size_t(face.element)]
                                       : &mesh.tets[4 * std::size_t(face.element - mesh.hexCount())];
    const int corners = hex ? 8 : 4;
    auto p = [&](std::uint32_t v, int a) { return mesh.nodes[3 * std::size_t(v) + a]; };
    double elementCentre[3] = {0, 0, 0}, faceCentre[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        for (int i = 0; i < corners; ++i) elementCentre[a] += p(element[i], a) / corners;
        for (int i = 0; i < n; ++i) faceCentre[a] += p(out[i], a) / n;
    }
    // The face's area vector (Newell's sum: exact for a triangle, the mean plane of a quad).
    double normal[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) {
        const std::uint32_t u = out[i], w = out[(i + 1) % n];
        normal[0] += (p(u, 1) - p(w, 1)) * (p(u, 2) + p(w, 2));
        normal[1] += (p(u, 2) - p(w, 2)) * (p(u, 0) + p(w, 0));
        normal[2] += (p(u, 0) - p(w, 0)) * (p(u, 1) + p(w, 1));
    }
    double outward = 0;
    for (int a = 0; a < 3; ++a) outward += normal[a] * (faceCentre[a] - elementCentre[a]);
    if (outward < 0) std::reverse(out.begin(), out.begin() + n);
    return n;
}

}  // namespace vdbmesh
