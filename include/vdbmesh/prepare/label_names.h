/// @file label_names.h
/// @brief A small table of label names ("22 L3" per line; '#' starts a comment), so that
/// --label takes names and element sets carry them.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace vdbmesh {

/// @throw InputError naming the file and line when a line is not "NUMBER NAME".
std::map<std::int32_t, std::string> readLabelNames(const std::string& path);

/// @brief `name` as an ABAQUS set name: letters, digits and '_', starting with a letter.
std::string abaqusSetName(const std::string& name);

/// @brief The label number for `text`: a number, or a name in `names`.
/// @throw UsageError when it is neither.
std::int32_t parseLabel(const std::string& text, const std::map<std::int32_t, std::string>& names);

}  // namespace vdbmesh
