/// @file file_hash.h
/// @brief SHA-256 of an input file, for provenance in mesh headers and reports.
#pragma once

#include <string>

namespace vdbmesh {

/// @brief Lower-case hex SHA-256 of the file's bytes (OpenSSL).
/// @throw std::runtime_error naming the file when it cannot be read.
std::string sha256File(const std::string& path);

}  // namespace vdbmesh
