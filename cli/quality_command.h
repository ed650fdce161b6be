/// @file quality_command.h
/// @brief `vdbmesh quality MESH`: element quality of any .inp or .vtu, ABAQUS-style criteria.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addQualityCommand(CLI::App& app);

}  // namespace vdbmesh::cli
