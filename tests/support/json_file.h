/// @file json_file.h
/// @brief Test helper: a JSON file (a report, a summary) parsed whole.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace vdbmesh::test {

inline nlohmann::json
readJson(const std::string& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

}  // namespace vdbmesh::test
