/// @file batch_command.h
/// @brief `vdbmesh batch MANIFEST`: many `mesh` jobs, concurrently within one thread budget,
/// each in its own process; complete outputs skipped, failures collected in a summary.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addBatchCommand(CLI::App& app);

}  // namespace vdbmesh::cli
