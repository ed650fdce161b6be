/// @file errors.h
/// @brief Typed errors: each kind maps to a documented exit code of the CLI.
///
/// | exit | meaning |
/// |---|---|
/// | 0 | full success |
/// | 1 | internal error (a bug: please report it) |
/// | 2 | usage: unknown option, bad option value |
/// | 3 | input: missing, unreadable, truncated or invalid scan |
/// | 4 | output: the output cannot be written |
/// | 5 | empty mesh: nothing is inside at the chosen isovalue (unless --allow-empty) |
/// | 6 | bad elements: `quality` found elements with non-positive volume or Jacobian |
/// | 7 | memory: the mesh's estimated memory exceeds --max-memory (mesh_memory_guard.h) |
/// | 8 | batch: one or more jobs failed (the summary names them; the others completed) |
/// | 128 + n | interrupted by signal n (SIGINT 130, SIGTERM 143, SIGHUP 129); outputs removed |
///
/// (An interrupted run removes its unfinished outputs: interruption.h.)
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vdbmesh {

/// @brief A library message with its parameters respelled. The library names a parameter in a
/// message as `{path}`, its path in PipelineParams (`{mesh.sdf}`, `{prepare.iso}`, `{threads}`),
/// never as a front end's option; `spell` gives each path's spelling, or nothing to leave the
/// token as it is. Only tokens of lower-case-led names and dots are parameters (a file name
/// with braces in a message stays whole unless it is exactly such a token).
std::string spellParameters(std::string_view text,
    const std::function<std::optional<std::string>(std::string_view)>& spell);

/// @brief Every parameter a library message may name: PipelineParams' fields by their path,
/// and the sweep's list of SDFs ("sweep.sdfs", sweepFile's argument).
const std::vector<std::string_view>& parameterPaths();

/// @brief The library's own spelling of a parameter path: the path itself, if it is one of
/// parameterPaths().
std::optional<std::string> libraryParameterName(std::string_view path);

/// @brief What every library error has beside what(): the message as the library wrote it,
/// parameters as `{path}` tokens, for a front end to respell (the CLI: as its options).
class ErrorText
{
public:
    explicit ErrorText(std::string text) : mText(std::move(text)) {}
    virtual ~ErrorText() = default;
    const std::string& text() const { return mText; }

private:
    std::string mText;
};

namespace detail {
/// what() spells the parameters as their paths; text() keeps the tokens.
template<class StdError>
class WordedError : public StdError, public ErrorText
{
public:
    explicit WordedError(const std::string& text)
        : StdError(spellParameters(text, libraryParameterName)), ErrorText(text)
    {}
};
}  // namespace detail

/// The input scan cannot be used; the message names the file and the cause.
struct InputError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

/// An output file cannot be written; the message names the file and the cause.
struct OutputError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

/// A bad option value (out of range, unknown name) of a front end, or a combination of
/// parameters the library refuses.
struct UsageError : detail::WordedError<std::invalid_argument>
{
    using detail::WordedError<std::invalid_argument>::WordedError;
};

/// @brief A pipeline parameter out of its range, or refused with another: which one, and the
/// value refused.
struct ParameterError : UsageError
{
    /// @param parameter its path in PipelineParams ("mesh.sdf")
    /// @param value the value refused, as text ("" when the combination is refused)
    /// @param text the message, naming parameters as `{path}` tokens
    ParameterError(std::string parameter, std::string value, const std::string& text)
        : UsageError(text), parameter(std::move(parameter)), value(std::move(value))
    {}
    std::string parameter;
    std::string value;
};

/// @brief A value as a ParameterError's text: the shortest decimal that reads back exactly.
std::string parameterValue(double value);

/// Nothing is inside at the isovalue.
struct EmptyMeshError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

/// `quality` found error elements (non-positive volume or Jacobian).
struct BadElementsError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

/// A library call was stopped through its Progress::cancel flag; nothing was written.
struct CancelledError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

/// `batch`: some jobs failed; the message names the first and the summary file.
struct JobsFailedError : detail::WordedError<std::runtime_error>
{
    using detail::WordedError<std::runtime_error>::WordedError;
};

enum ExitCode : int {
    EXIT_OK = 0,
    EXIT_INTERNAL = 1,
    EXIT_USAGE = 2,
    EXIT_INPUT = 3,
    EXIT_OUTPUT = 4,
    EXIT_EMPTY_MESH = 5,
    EXIT_BAD_ELEMENTS = 6,
    EXIT_MEMORY = 7,
    EXIT_JOBS_FAILED = 8,
};

}  // namespace vdbmesh
