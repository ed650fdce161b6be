/// @file child_process.h
/// @brief Runs this program's own binary as a child (one batch job): a crash, an abort inside a
/// reader library or a runaway allocation ends that job, never the batch.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace vdbmesh::cli {

/// @brief Starts `/proc/self/exe args...` with stdin and stdout on /dev/null and stderr into
/// `stderrPath`. The child gets SIGTERM when this process dies (even by SIGKILL), so a killed
/// batch leaves no job running on and, jobs removing their unfinished outputs on SIGTERM, no
/// partial file. @throw std::runtime_error if fork fails.
pid_t startSelf(const std::vector<std::string>& args, const std::string& stderrPath);

/// @brief Waits for any child; returns its pid and sets `exitCode` (128 + n if killed by
/// signal n, as a shell reports it), or returns -1 when there is no child.
pid_t waitForChild(int& exitCode);

}  // namespace vdbmesh::cli
