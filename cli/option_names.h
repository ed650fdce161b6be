// The command line's words for the library's parameters, for its one-line error messages.
#pragma once

#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vdbmesh::cli {

/// @brief The option that sets a library parameter: "mesh.sdf" -> "--sdf"; nothing for a path
/// no option sets.
std::optional<std::string> optionName(std::string_view parameter);

/// @brief The parameters `mesh`'s option sets: "--density" -> fe.bone.densityIntercept and
/// fe.bone.densitySlope; none for an option of the command line's own (--report, --quiet).
std::vector<std::string> parametersOfOption(std::string_view option);

/// @brief An error's message as the command line words it: the library's parameter tokens
/// (vdbmesh/errors.h) as the options that set them; other errors' what() as it is.
std::string commandLineMessage(const std::exception& error);

}  // namespace vdbmesh::cli
