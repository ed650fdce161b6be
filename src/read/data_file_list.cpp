#include "read/data_file_list.h"

#include "util/text_case.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace vdbmesh::detail {

namespace {

bool
isNumberPattern(const std::string& pattern)
{
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        std::size_t j = i + 1;
        if (j < pattern.size() && pattern[j] == '%') {
            i = j;
            continue;
        }
        const std::size_t widthStart = j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        if (j - widthStart > 2) return false;
        if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'u' && pattern[j] != 'i'))
            return false;
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

}  // namespace

bool
readBoundedLine(std::istream& in, std::string& line, std::size_t limit)
{
    line.clear();
    for (int c; (c = in.get()) != EOF;) {
        if (c == '\n') return true;
        line += char(c);
        if (line.size() > limit) return false;
    }
    return !line.empty();
}

std::string
inFolder(const std::filesystem::path& folder, const std::string& name)
{
    return std::filesystem::path(name).is_absolute() ? name : (folder / name).string();
}

std::optional<std::vector<std::string>>
numberedFiles(const std::string& pattern, long long min, long long max, long long step,
    const std::filesystem::path& folder)
{
    constexpr long long kLargestNumber = 1000000000;
    // (max - min) / step truncates toward zero: 3..2 by 6 is 0, not negative, and made no
    // names at all (a fuzz finding: a division by zero in the caller). The sign test is exact.
    if (!isNumberPattern(pattern) || step == 0 || std::llabs(min) > kLargestNumber ||
        std::llabs(max) > kLargestNumber || std::llabs(step) > kLargestNumber ||
        (step > 0 ? max < min : max > min) || std::size_t((max - min) / step) >= kMaxDataFiles)
        return std::nullopt;
    std::vector<std::string> names;
    for (long long i = min; step > 0 ? i <= max : i >= max; i += step) {
        std::vector<char> name(pattern.size() + 32);
        std::snprintf(name.data(), name.size(), pattern.c_str(), static_cast<int>(i));
        names.push_back(inFolder(folder, name.data()));
    }
    return names;
}

std::optional<std::vector<std::string>>
listedFiles(std::istream& rest, const std::filesystem::path& folder, std::size_t lineLimit)
{
    std::vector<std::string> names;
    std::string line;
    while (readBoundedLine(rest, line, lineLimit)) {
        line = trimmed(line);
        if (!line.empty()) names.push_back(inFolder(folder, line));
        if (names.size() > kMaxDataFiles) return std::nullopt;
    }
    if (line.size() > lineLimit || names.empty()) return std::nullopt;
    return names;
}

}  // namespace vdbmesh::detail
