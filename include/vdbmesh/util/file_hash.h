/// @file file_hash.h
/// @brief SHA-256 of an input file, for provenance in mesh headers and reports, and of text.
#pragma once

#include <string>

namespace vdbmesh {

/// @brief Lower-case hex SHA-256 (OpenSSL) of the file's bytes; of a directory (a DICOM
/// series), of its regular files in name order, each as its name, a NUL, then its bytes.
/// @throw InputError naming the file when it cannot be read.
std::string sha256File(const std::string& path);

/// @brief Lower-case hex SHA-256 of `bytes`.
std::string sha256Text(const std::string& bytes);

}  // namespace vdbmesh
