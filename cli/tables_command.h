/// @file tables_command.h
/// @brief `vdbmesh tables`: generate, check or write the cut-cell element tables.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

/// @brief Registers the `tables` subcommand on `app`.
void addTablesCommand(CLI::App& app);

}  // namespace vdbmesh::cli
