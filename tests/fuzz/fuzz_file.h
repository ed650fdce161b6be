/// @file fuzz_file.h
/// @brief The readers take paths (as the CLI does), so each fuzz input is written to one
/// per-process file first; the file is reused for every input of the run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace vdbmesh::fuzz {

/// @brief Writes `size` bytes to $TMPDIR/vdbmesh-fuzz-<pid><extension> and returns the path.
inline std::string
writeFuzzFile(const std::uint8_t* data, std::size_t size, const std::string& extension)
{
    const char* tmp = std::getenv("TMPDIR");
    const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/vdbmesh-fuzz-" +
        std::to_string(::getpid()) + extension;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
        std::perror(path.c_str());
        std::abort();  // the harness itself failed, not the code under test
    }
    return path;
}

}  // namespace vdbmesh::fuzz
