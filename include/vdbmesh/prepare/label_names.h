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

/// @brief The names of a label-name table as ABAQUS set names (abaqusSetName of each).
std::map<std::int32_t, std::string> labelSetNames(const std::map<std::int32_t, std::string>& names);

/// @brief The one name of `label`'s element set, material and surface: its entry of `setNames`
/// (labelSetNames), else LABEL_<label>.
std::string labelSetName(std::int32_t label, const std::map<std::int32_t, std::string>& setNames);

/// @brief The label number for `text`: a number, or a name in `names`.
/// @throw UsageError when it is neither.
std::int32_t parseLabel(const std::string& text, const std::map<std::int32_t, std::string>& names);

}  // namespace vdbmesh
