/// @file output_files.h
/// @brief Small outputs of the commands (reports, tables, plots), written whole or not at all.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace vdbmesh::cli {

/// @throw OutputError naming the file.
void writeTextFile(const std::string& path, const std::string& text);

/// @brief Indented JSON and a final newline.
void writeJsonFile(const std::string& path, const nlohmann::json& value);

}  // namespace vdbmesh::cli
