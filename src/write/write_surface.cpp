// The boundary surface (boundary_faces.h), outward-facing, for CAD, printing and viewers:
// binary STL (triangles, float coordinates as the format has them) and binary PLY (the
// boundary nodes in double precision, faces as they are: triangles, or quads in voxel mode).
#include "write/exchange_writers.h"

#include "vdbmesh/mesh/boundary_faces.h"
#include "vdbmesh/mesh/element_faces.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vdbmesh::detail {

namespace {

// One line of text for a header or comment: the heading lines joined, without line breaks.
std::string
headingText(const MeshFileOptions& options)
{
    std::string text;
    for (const auto& line : options.heading) text += (text.empty() ? "" : " | ") + line;
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    return text;
}

}  // namespace

void
writeStl(TextOutput& out, const VolumeMesh& mesh, const std::vector<ElementFace>& faces,
    const MeshFileOptions& options)
{
    std::uint64_t triangles = 0;
    std::array<std::uint32_t, 4> c;
    for (const auto& f : faces) triangles += faceCorners(mesh, f.element, f.face, c) - 2;
    if (triangles > 0xffffffffull)
        throw OutputError(
            "the surface has more than 2^32 - 1 triangles, more than STL can hold (use .ply)");
    // 80 bytes that must not start with "solid" (readers would take the file for ASCII STL).
    char header[80];
    std::memset(header, ' ', sizeof header);
    const std::string text = "binary STL, boundary surface: " + headingText(options);
    std::memcpy(header, text.data(), std::min(text.size(), sizeof header));
    out.put(header, sizeof header);
    putRaw(out, std::uint32_t(triangles));
    auto putTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
        const double* p[3] = {&mesh.nodes[3 * std::size_t(a)], &mesh.nodes[3 * std::size_t(b)],
            &mesh.nodes[3 * std::size_t(d)]};
        const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
        const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        double n[3] = {
            u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (double& x : n) x = len > 0 ? x / len : 0.0;
        for (double x : n) putRaw(out, float(x));
        for (const double* q : p) {
            for (int a = 0; a < 3; ++a) putRaw(out, float(q[a]));
        }
        putRaw(out, std::uint16_t(0));
    };
    for (const auto& f : faces) {
        const int n = outwardFaceCorners(mesh, f, c);
        putTriangle(c[0], c[1], c[2]);
        if (n == 4) putTriangle(c[0], c[2], c[3]);
    }
}

void
writePly(TextOutput& out, const VolumeMesh& mesh, const std::vector<ElementFace>& faces,
    const MeshFileOptions& options)
{
    // The surface's own vertices: its nodes, ascending, renumbered from 0.
    std::vector<std::uint32_t> vertexOf(mesh.nodeCount(), 0xffffffffu);
    std::array<std::uint32_t, 4> c;
    for (const auto& f : faces) {
        const int n = faceCorners(mesh, f.element, f.face, c);
        for (int i = 0; i < n; ++i) vertexOf[c[i]] = 0;
    }
    std::uint32_t vertices = 0;
    for (auto& v : vertexOf) {
        if (v == 0) v = vertices++;
    }
    out.put("ply\nformat binary_little_endian 1.0\ncomment " + headingText(options) +
        "\nelement vertex " + std::to_string(vertices) +
        "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
        std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n");
    for (std::uint64_t n = 0; n < mesh.nodeCount(); ++n) {
        if (vertexOf[n] != 0xffffffffu)
            out.put(reinterpret_cast<const char*>(&mesh.nodes[3 * n]), 3 * sizeof(double));
    }
    for (const auto& f : faces) {
        const int n = outwardFaceCorners(mesh, f, c);
        putRaw(out, std::uint8_t(n));
        for (int i = 0; i < n; ++i) putRaw(out, std::int32_t(vertexOf[c[i]]));
    }
}

}  // namespace vdbmesh::detail
