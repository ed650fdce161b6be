/// @file whole_file.h
/// @brief A file's bytes in one string, read at its size: no growing buffer copied on the way.
#pragma once

#include <string>

namespace vdbmesh {

/// @brief The bytes of `path`. @throw InputError "PATH: cannot open WHAT" (`what` defaults to
/// "for reading") or "PATH: read error".
std::string readWholeFile(const std::string& path, const std::string& what = "for reading");

}  // namespace vdbmesh
