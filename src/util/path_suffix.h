/// @file path_suffix.h
/// @brief Whether a file name ends in an extension: how the readers and writers pick a format.
#pragma once

#include <string_view>

namespace vdbmesh::detail {

inline bool
endsWith(std::string_view s, std::string_view suffix)
{
    return s.size() >= suffix.size() &&
        s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace vdbmesh::detail
