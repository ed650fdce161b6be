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
/// | 7 | memory: the mesh's estimated memory exceeds --max-memory (mesh_memory.h) |
/// | 8 | batch: one or more jobs failed (the summary names them; the others completed) |
/// | 128 + n | interrupted by signal n (SIGINT 130, SIGTERM 143, SIGHUP 129); unfinished outputs removed (interruption.h) |
#pragma once

#include <stdexcept>
#include <string>

namespace vdbmesh {

/// The input scan cannot be used; the message names the file and the cause.
struct InputError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// An output file cannot be written; the message names the file and the cause.
struct OutputError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// A bad option value (out of range, unknown name).
struct UsageError : std::invalid_argument
{
    using std::invalid_argument::invalid_argument;
};

/// Nothing is inside at the isovalue.
struct EmptyMeshError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// `quality` found error elements (non-positive volume or Jacobian).
struct BadElementsError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// A library call was stopped through its Progress::cancel flag; nothing was written.
struct CancelledError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// `batch`: some jobs failed; the message names the first and the summary file.
struct JobsFailedError : std::runtime_error
{
    using std::runtime_error::runtime_error;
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
