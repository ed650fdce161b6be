// The library in one call: `mesh_file INPUT OUTPUT [ISO]` meshes a scan with the defaults of
// `vdbmesh mesh` and writes the mesh in the format of OUTPUT's extension, the same bytes as
// `vdbmesh mesh INPUT -o OUTPUT --iso ISO`.
#include "vdbmesh/util/errors.h"
#include "vdbmesh/vdbmesh.h"

#include <cstdlib>
#include <iostream>
#include <string>

int
main(int argc, char** argv)
{
    if (argc < 3 || argc > 4) {
        std::cerr << "usage: mesh_file INPUT OUTPUT [ISO]\n";
        return vdbmesh::EXIT_USAGE;
    }
    vdbmesh::PipelineParams params;  // every field at its default
    if (argc == 4) params.prepare.iso = std::strtod(argv[3], nullptr);
    try {
        vdbmesh::PipelineResult result = vdbmesh::meshFile(argv[1], params);
        vdbmesh::writeResult(argv[2], result, params);
        const vdbmesh::MeshSizes sizes = result.meshSizes();
        std::cout << argv[2] << ": " << sizes.nodes << " nodes, " << sizes.elements()
                  << " elements\n";
    } catch (const std::exception& e) {
        std::cerr << "mesh_file: " << e.what() << "\n";
        return vdbmesh::EXIT_INTERNAL;
    }
    return vdbmesh::EXIT_OK;
}
