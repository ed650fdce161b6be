#include "vdbmesh/mesh/boundary_faces.h"

#include "vdbmesh/mesh/element_faces.h"

#include "mesh/face_key.h"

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
    // Sort the faces by their node sets; a key that occurs once is a face of one element. The
    // boundary of a marching-cubes mesh is made of edge nodes only, and a face's twin has the
    // same nodes, so only faces whose nodes are all edge nodes need sorting: a few percent of
    // all faces (every face, in a voxel mesh, which has no edge nodes).
    const bool voxelMesh = mesh.edgeNodes == 0;
    const std::uint64_t firstEdge = mesh.cornerNodes, endEdge = mesh.cornerNodes + mesh.edgeNodes;
    auto candidate = [&](const std::array<std::uint32_t, 4>& corners, int count) {
        for (int i = 0; i < count; ++i) {
            if (!voxelMesh && (corners[i] < firstEdge || corners[i] >= endEdge)) return false;
        }
        return true;
    };
    const std::uint64_t hexes = mesh.hexCount(), elements = hexes + mesh.tetCount();
    // Two passes over fixed blocks of elements: count the candidates, then write them at the
    // block's offset, so the records come in element order whatever the threads.
    constexpr std::uint64_t kBlock = 1 << 14;
    const std::uint64_t blocks = (elements + kBlock - 1) / kBlock;
    std::vector<std::uint64_t> blockStart(blocks + 1, 0);
    auto forEachCandidate = [&](std::uint64_t block, auto&& fn) {
        for (std::uint64_t element = block * kBlock;
             element < std::min(elements, (block + 1) * kBlock); ++element) {
            const int faces = element < hexes ? 6 : 4;
            for (int f = 1; f <= faces; ++f) {
                std::array<std::uint32_t, 4> corners;
                const int count = faceCorners(mesh, element, f, corners);
                if (candidate(corners, count)) fn(element, f, corners, count);
            }
        }
    };
    tbb::parallel_for(std::uint64_t(0), blocks, [&](std::uint64_t b) {
        std::uint64_t n = 0;
        forEachCandidate(
            b, [&](std::uint64_t, int, const std::array<std::uint32_t, 4>&, int) { ++n; });
        blockStart[b + 1] = n;
    });
    for (std::uint64_t b = 0; b < blocks; ++b) blockStart[b + 1] += blockStart[b];
    std::vector<FaceRecord> records(blockStart[blocks]);
    tbb::parallel_for(std::uint64_t(0), blocks, [&](std::uint64_t b) {
        FaceRecord* r = &records[blockStart[b]];
        forEachCandidate(b,
            [&](std::uint64_t element, int f, const std::array<std::uint32_t, 4>& corners,
                int count) {
                *r++ = FaceRecord{
                    detail::FaceKey::of(corners, count), {std::uint32_t(element), std::uint8_t(f)}};
            });
    });
    // A total order (key, element, face), so the parallel sort's result never depends on threads.
    tbb::parallel_sort(
        records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) {
            if (a.key != b.key) return a.key < b.key;
            return a.face.element != b.face.element ? a.face.element < b.face.element
                                                    : a.face.face < b.face.face;
        });
    std::vector<ElementFace> faces;
    for (std::size_t i = 0; i < records.size();) {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].key == records[i].key) ++j;
        if (j - i == 1) faces.push_back(records[i].face);
        i = j;
    }
    std::sort(faces.begin(), faces.end(), [](const ElementFace& a, const ElementFace& b) {
        return a.element != b.element ? a.element < b.element : a.face < b.face;
    });
    return faces;
}

int
outwardFaceCorners(
    const VolumeMesh& mesh, const ElementFace& face, std::array<std::uint32_t, 4>& out)
{
    const int n = faceCorners(mesh, face.element, face.face, out);
    const bool hex = face.element < mesh.hexCount();
    const std::uint32_t* element = hex
        ? &mesh.hexes[8 * std::size_t(face.element)]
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
