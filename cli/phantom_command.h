/// @file phantom_command.h
/// @brief `vdbmesh phantom SHAPE -o FILE ...`: write a synthetic CT volume.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addPhantomCommand(CLI::App& app);

}  // namespace vdbmesh::cli
