#include "vdbmesh/prepare/label_names.h"

#include "vdbmesh/util/errors.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

namespace vdbmesh {

std::map<std::int32_t, std::string>
readLabelNames(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the label names");
    std::map<std::int32_t, std::string> names;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream s(line);
        long label;
        std::string name;
        if (!(s >> label)) {
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            throw InputError(path + ":" + std::to_string(number) + ": expected \"NUMBER NAME\"");
        }
        if (!(s >> name))
            throw InputError(path + ":" + std::to_string(number) + ": label " +
                std::to_string(label) + " has no name");
        names[std::int32_t(label)] = name;
    }
    return names;
}

std::string
abaqusSetName(const std::string& name)
{
    std::string out;
    for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "L_" + out;
    return out;
}

std::map<std::int32_t, std::string>
labelSetNames(const std::map<std::int32_t, std::string>& names)
{
    std::map<std::int32_t, std::string> setNames;
    for (const auto& [label, name] : names) setNames[label] = abaqusSetName(name);
    return setNames;
}

std::string
labelSetName(std::int32_t label, const std::map<std::int32_t, std::string>& setNames)
{
    const auto named = setNames.find(label);
    return named != setNames.end() ? named->second : "LABEL_" + std::to_string(label);
}

std::int32_t
parseLabel(const std::string& text, const std::map<std::int32_t, std::string>& names)
{
    if (!text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-')) {
        std::int32_t v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec == std::errc::result_out_of_range)
            throw ParameterError("prepare.labels", text,
                "{prepare.labels} " + text + ": out of the range of label values");
        if (r.ec == std::errc() && r.ptr == text.data() + text.size()) return v;
    }
    for (const auto& [label, name] : names) {
        if (name == text) return label;
    }
    throw ParameterError("prepare.labels", text,
        "{prepare.labels} " + text + ": neither a number nor a name in {prepare.labelNamesFile}");
}

}  // namespace vdbmesh
