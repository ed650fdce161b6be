/// @file info_command.h
/// @brief `vdbmesh info SCAN|DIR`: what a scan is, or which DICOM series a directory holds.
#pragma once

namespace CLI {
class App;
}

namespace vdbmesh::cli {

void addInfoCommand(CLI::App& app);

}  // namespace vdbmesh::cli
