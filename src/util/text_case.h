/// @file text_case.h
/// @brief ASCII upper case, for the case-insensitive names of decks and solver printouts; text
/// from a file made fit for a one-line message.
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

}  // namespace vdbmesh::detail
