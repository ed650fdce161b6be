#include "vdbmesh/boundary_faces.h"

#include "vdbmesh/element_faces.h"

#include "face_key.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>

namespace vdbmesh {

namespace {

struct FaceRecord
{
    detail::FaceKey key;
    ElementFace face;
};

}  // namespace

std::vector<ElementFace>
boundaryFaces(const VolumeMesh& mesh)
{
    // Sort every face by its node set; a key that occurs once is a face of one element.
    const std::uint64_t hexes = mesh.hexCount(), tets = mesh.tetCount();
    std::vector<FaceRecord> records(6 * hexes + 4 * tets);
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, hexes + tets), [&](const tbb::blocked_range<std::uint64_t>& range) {
        for (std::uint64_t element = range.begin(); element < range.end(); ++element) {
            const bool hex = element < hexes;
            const int faces = hex ? 6 : 4;
            FaceRecord* r = &records[hex ? 6 * element : 6 * hexes + 4 * (element - hexes)];
            for (int f = 1; f <= faces; ++f, ++r) {
                std::array<std::uint32_t, 4> corners;
                const int count = faceCorners(mesh, element, f, corners);
                *r = FaceRecord{detail::FaceKey::of(corners, count), {std::uint32_t(element), std::uint8_t(f)}};
            }
        }
    });
    // A total order (key, element, face), so the parallel sort's result never depends on threads.
    tbb::parallel_sort(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) {
        if (a.key != b.key) return a.key < b.key;
        return a.face.element != b.face.element ? a.face.element < b.face.element : a.face.face < b.face.face;
    });
    const bool voxelMesh = mesh.edgeNodes == 0;
    const std::uint64_t firstEdge = mesh.cornerNodes, endEdge = mesh.cornerNodes + mesh.edgeNodes;
    std::vector<ElementFace> faces;
    for (std::size_t i = 0; i < records.size();) {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].key == records[i].key) ++j;
        if (j - i == 1) {
            // All its nodes edge nodes (the unused fourth corner of a triangle is ~0).
            bool surface = true;
            const detail::FaceKey& k = records[i].key;
            for (const std::uint64_t v : {k.high >> 32, k.high & 0xffffffffu, k.low >> 32, k.low & 0xffffffffu}) {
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
