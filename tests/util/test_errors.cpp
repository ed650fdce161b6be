// The library's errors: parameters named by their PipelineParams path, respelled by a front end
// (the command line: as its options), and carried with the value refused.
#include "option_names.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/vdbmesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace vdbmesh {
namespace {

std::optional<std::string>
upperCase(std::string_view name)
{
    if (name != "mesh.sdf" && name != "threads") return std::nullopt;
    std::string out(name);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

TEST(Errors, ParameterTokensAreRespelledAndNothingElse)
{
    EXPECT_EQ(
        spellParameters("{mesh.sdf} must be in [0, 1]", upperCase), "MESH.SDF must be in [0, 1]");
    EXPECT_EQ(spellParameters("{threads} and {mesh.sdf}.", upperCase), "THREADS and MESH.SDF.");
    // Not tokens: names the spelling does not know, upper-case or digit-led names, other
    // characters, an unclosed brace, a brace at the very end.
    for (const std::string text : {"/scans/{fe.axis}/ct.nii: unreadable", "{Mesh.sdf}", "{1}",
             "{mesh sdf}", "{mesh.sdf", "a {", "{}", "{{mesh.sdf}"}) {
        const std::string expected = text == "{{mesh.sdf}" ? "{MESH.SDF" : text;
        EXPECT_EQ(spellParameters(text, upperCase), expected) << text;
    }
}

TEST(Errors, WhatNamesParametersByTheirPath)
{
    PipelineParams params;
    params.mesh.sdf = 1.5;
    try {
        checkParams(params);
        FAIL() << "an SDF of 1.5 was accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.parameter, "mesh.sdf");
        EXPECT_EQ(e.value, "1.5");
        EXPECT_STREQ(e.what(), "mesh.sdf must be in [0, 1]");
        EXPECT_EQ(cli::commandLineMessage(e), "--sdf must be in [0, 1]");
    }
    params = PipelineParams{};
    params.improve.relaxShift = 0.3;
    params.fe.loadCase = LoadCase::COMPRESSION;
    try {
        checkParams(params);
        FAIL() << "a relaxation shift of 0.3 was accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.parameter, "improve.relaxShift");
        EXPECT_EQ(e.value, "0.3");
    }
    params = PipelineParams{};
    params.fe.loadCase = LoadCase::COMPRESSION;
    try {
        checkParams(params);
        FAIL() << "a deck without materials was accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.parameter, "fe.loadCase");
        EXPECT_STREQ(e.what(),
            "fe.loadCase needs fe.material or fe.boneMaterials: the elements need a material first "
            "(E,nu or HU materials)");
        EXPECT_EQ(cli::commandLineMessage(e),
            "--deck needs --material or --bone-materials: the elements need a material first "
            "(E,nu or HU materials)");
    }
    // What is not a library error keeps its own words.
    EXPECT_EQ(cli::commandLineMessage(std::runtime_error("{mesh.sdf}")), "{mesh.sdf}");
}

// The string literals of a C++ source, comments and character literals skipped.
std::vector<std::string>
stringLiterals(const std::string& code)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < code.size(); ++i) {
        if (code.compare(i, 2, "//") == 0) {
            i = code.find('\n', i);
            if (i == std::string::npos) break;
        } else if (code.compare(i, 2, "/*") == 0) {
            i = code.find("*/", i + 2);
            if (i == std::string::npos) break;
            ++i;
        } else if (code[i] == '\'' || code[i] == '"') {
            const char quote = code[i];
            std::string literal;
            for (++i; i < code.size() && code[i] != quote; ++i) {
                if (code[i] == '\\')
                    ++i;
                else
                    literal += code[i];
            }
            if (quote == '"') out.push_back(literal);
        }
    }
    return out;
}

// Every {token} inside a string literal of the library's sources, and every parameter path,
// is a parameter the library knows and an option the command line has: a message cannot name
// a parameter that either side would print as a raw token.
TEST(Errors, EveryTokenInTheLibraryIsAParameterWithAnOption)
{
    const std::filesystem::path src = std::filesystem::path(VDBMESH_SOURCE_DIR) / "src";
    std::set<std::string> used;
    const auto collect = [&used](std::string_view name) {
        used.insert(std::string(name));
        return std::optional<std::string>(std::string(name));
    };
    for (const auto& entry : std::filesystem::recursive_directory_iterator(src)) {
        if (entry.path().extension() != ".cpp" && entry.path().extension() != ".h") continue;
        std::ifstream in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        for (const std::string& literal : stringLiterals(text.str()))
            spellParameters(literal, collect);
    }
    EXPECT_GE(used.size(), 30u) << "the scan of " << src << " found too few tokens";
    for (const std::string& name : used) {
        EXPECT_TRUE(libraryParameterName(name).has_value())
            << "{" << name << "} is not a parameter path";
    }
    for (std::string_view path : parameterPaths()) {
        EXPECT_TRUE(cli::optionName(path).has_value()) << path << " has no option";
    }
}

}  // namespace
}  // namespace vdbmesh
