/// @file mesh_command.h
/// @brief `vdbmesh mesh INPUT -o OUTPUT ...`: read a scan, mesh it, write the mesh.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addMeshCommand(CLI::App& app);

}  // namespace vdbmesh::cli
