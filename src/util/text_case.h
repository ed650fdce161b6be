/// @file text_case.h
/// @brief ASCII upper case, for the case-insensitive names of decks and solver printouts.
#pragma once

#include <cctype>
#include <string>

namespace vdbmesh::detail {

inline std::string
upper(std::string s)
{
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace vdbmesh::detail
