/// @file run_command.h
/// @brief Runs a shell command for end-to-end tests, capturing its exit code and output.
#pragma once

#include <cstdlib>
#include <string>

namespace vdbmesh::test {

struct CommandResult
{
    int exitCode = -1;
    std::string out;  ///< stdout
    std::string err;  ///< stderr
    long maxRssKb =
        0;  ///< peak resident memory of the command (and what it waited for), KiB; 0 if unknown
};

/// @brief Runs `command` with /bin/sh in `workDir`, stdin from /dev/null.
CommandResult runCommand(const std::string& command, const std::string& workDir);

/// @brief True for the files runCommand leaves in its `workDir` (the command's output and its
/// peak memory), which tests of "no other file is left" skip.
inline bool
isCommandCapture(const std::string& fileName)
{
    return fileName == ".stdout" || fileName == ".stderr" || fileName == ".peak_rss";
}

/// @brief True when CalculiX's `ccx` is on the PATH.
inline bool
haveCcx()
{
    return std::system("command -v ccx >/dev/null 2>&1") == 0;
}

/// @brief The vdbmesh binary under test: the build's, or $VDBMESH_CLI (to test an installed
/// binary, or to run a long study while the build tree is rebuilt).
inline std::string
cliPath()
{
    const char* path = std::getenv("VDBMESH_CLI");
    return path && *path ? path : VDBMESH_CLI;
}

}  // namespace vdbmesh::test
