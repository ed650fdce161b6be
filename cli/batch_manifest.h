/// @file batch_manifest.h
/// @brief The jobs of `vdbmesh batch`: a CSV (header row with input, output and optionally
/// options; "#" comments) or JSON (an array of {input, output, options}, or {"jobs": [...]})
/// manifest. Relative paths are taken from the manifest's folder, so a manifest moves with its
/// data; options are `vdbmesh mesh` options, as a string split like a shell's words or as an
/// array.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vdbmesh::cli {

struct BatchJob
{
    std::size_t number = 0;  ///< 1-based, in manifest order: what --shard and the summary count
    std::string input, output;
    std::vector<std::string> options;
};

/// @throw InputError naming the manifest, the line (CSV) or job (JSON) and the problem: a
/// missing or unknown column, an unterminated quote, an output twice, an option the batch
/// sets itself (-o, --threads, --report, --quiet).
std::vector<BatchJob> readManifest(const std::string& path);

/// @brief Words as a POSIX shell splits them: blanks separate, '...' and "..." quote, a
/// backslash escapes the next character. @throw std::invalid_argument on an open quote.
std::vector<std::string> splitWords(const std::string& text);

}  // namespace vdbmesh::cli
