/// @file fe_run_command.h
/// @brief `vdbmesh fe-run DECK.inp`: solve a deck with CalculiX, print the reaction and the
/// stiffness, and convert the .frd results to .vtu.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addFeRunCommand(CLI::App& app);

}  // namespace vdbmesh::cli
