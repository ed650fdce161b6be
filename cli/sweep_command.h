/// @file sweep_command.h
/// @brief `vdbmesh sweep SCAN --iso V --sdf 0:1:0.1`: the paper's Table 3 for any scan.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addSweepCommand(CLI::App& app);

}  // namespace vdbmesh::cli
