/// @file text_case.h
/// @brief ASCII upper case, for the case-insensitive names of decks and solver printouts; text
/// from a file made fit for a one-line message; a header line without its surrounding blanks.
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

/// @brief At most `limit` characters of `text` (then "..."), each unprintable one as '?': a
/// file's bytes quoted in a one-line error.
inline std::string
shownInMessage(std::string text, std::size_t limit = 40)
{
    if (text.size() > limit) text = text.substr(0, limit) + "...";
    for (char& c : text) c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return text;
}

/// @brief `s` without the spaces, tabs and carriage returns at its ends.
inline std::string
trimmed(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace vdbmesh::detail
