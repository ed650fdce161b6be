#include "support/mesh_pipeline.h"

#include "vdbmesh/read/scan.h"

namespace vdbmesh::test {

CheckMesh
toCheckMesh(const VolumeMesh& mesh)
{
    CheckMesh check;
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
        check.nodes.push_back({mesh.nodes[3 * n], mesh.nodes[3 * n + 1], mesh.nodes[3 * n + 2]});
    auto add = [&](const std::vector<std::uint32_t>& conn, int n, ElementKind kind) {
        for (std::size_t e = 0; e < conn.size(); e += std::size_t(n)) {
            CheckElement el;
            el.kind = kind;
            for (int i = 0; i < n; ++i) el.nodes[i] = int(conn[e + i]);
            check.elements.push_back(el);
        }
    };
    add(mesh.hexes, 8, ElementKind::HEX);
    add(mesh.tets, 4, ElementKind::TET);
    add(mesh.pyramids, 5, ElementKind::PYRAMID);
    return check;
}

VolumeMesh
meshAndImprove(
    const Scan& scan, const MeshParams& params, const ImproveParams& improve, ImproveReport* report)
{
    VolumeMesh mesh = meshScan(scan, params);
    const ImproveReport r = improveMesh(mesh, scan.geometry, params.mode, improve);
    if (report) *report = r;
    return mesh;
}

WrittenMesh
meshAndReadBack(const DenseImage& image, const MeshParams& params, const std::string& stem,
    InpDialect dialect, const std::optional<ImproveParams>& improve, ImproveReport* report)
{
    WrittenMesh out;
    const Scan scan = denseToScan(image);
    out.mesh = improve ? meshAndImprove(scan, params, *improve, report) : meshScan(scan, params);
    MeshFileOptions options;
    options.dialect = dialect;
    options.heading = {"test mesh"};
    writeMesh(stem + ".inp", out.mesh, options);
    writeMesh(stem + ".vtu", out.mesh, options);
    out.inp = readInp(stem + ".inp");
    out.vtu = readVtu(stem + ".vtu");
    return out;
}

}  // namespace vdbmesh::test
