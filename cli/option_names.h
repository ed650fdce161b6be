// The command line's words for the library's parameters, for its one-line error messages.
#pragma once

#include <exception>
#include <optional>
#include <string>
#include <string_view>

namespace vdbmesh::cli {

/// @brief The option that sets a library parameter: "mesh.sdf" -> "--sdf"; nothing for a path
/// no option sets.
std::optional<std::string> optionName(std::string_view parameter);

/// @brief An error's message as the command line words it: the library's parameter tokens
/// (vdbmesh/errors.h) as the options that set them; other errors' what() as it is.
std::string commandLineMessage(const std::exception& error);

}  // namespace vdbmesh::cli
