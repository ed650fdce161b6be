#include "support/mesh_pipeline.h"

#include "vdbmesh/scan.h"

namespace vdbmesh::test {

WrittenMesh
meshAndReadBack(const DenseImage& image, const MeshParams& params, const std::string& stem,
    InpDialect dialect)
{
    WrittenMesh out;
    const Scan scan = denseToScan(image);
    out.mesh = meshScan(scan, params);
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
