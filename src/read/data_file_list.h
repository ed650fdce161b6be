/// @file data_file_list.h
/// @brief The data files a detached image header names, as NRRD and MetaImage both allow: one
/// name, a LIST of names (one a line, to the end of the header), or a printf pattern with a
/// number range ("slice_%03d.raw 1 93 1"). Names are relative to the header's folder. The
/// header is not trusted with a format string.
#pragma once

#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace vdbmesh::detail {

constexpr std::size_t kMaxDataFiles = std::size_t(1) << 20;

/// @brief std::getline with a bound: a file that is not a header may have no line ends at all.
/// False at the end of the stream, or on a line longer than `limit` (then `line` is partial).
bool readBoundedLine(std::istream& in, std::string& line, std::size_t limit);

/// @brief `name` in `folder`, unless it is absolute.
std::string inFolder(const std::filesystem::path& folder, const std::string& name);

/// @brief The names of "PATTERN MIN MAX STEP"; nullopt when the pattern is not exactly one
/// integer conversion of at most two digits of width (a width of 10^9 takes printf seconds a
/// name; %s or %n would read or write through a missing argument), a number is beyond 10^9
/// (keeps MAX - MIN exact), the step is 0 or walks away from MAX, or there would be more than
/// kMaxDataFiles names. Never an empty list.
std::optional<std::vector<std::string>> numberedFiles(const std::string& pattern, long long min,
    long long max, long long step, const std::filesystem::path& folder);

/// @brief The names listed one a line (trimmed, blank lines skipped) from `rest` to its end;
/// nullopt for none, a line longer than `lineLimit` or more than kMaxDataFiles names.
std::optional<std::vector<std::string>> listedFiles(
    std::istream& rest, const std::filesystem::path& folder, std::size_t lineLimit);

}  // namespace vdbmesh::detail
