/// @file mesh_command.h
/// @brief `vdbmesh mesh INPUT -o OUTPUT ...`: read a scan, mesh it, write the mesh.
#pragma once

#include "vdbmesh/vdbmesh.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addMeshCommand(CLI::App& app);

/// @brief What a `mesh` command line (its arguments after the word "mesh") asks for, parsed as
/// `mesh` parses it, without running it: batch's view of a job.
struct MeshJob
{
    PipelineParams params;
    std::string input, output;
};
/// @throw UsageError when `mesh` would refuse the arguments.
MeshJob parseMeshJob(const std::vector<std::string>& arguments);

}  // namespace vdbmesh::cli
