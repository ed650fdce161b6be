/// @file interruption.h
/// @brief What an interrupted run leaves: nothing. SIGINT, SIGTERM and SIGHUP remove every
/// unfinished output (AtomicFile's temporaries), print one line and exit with 128 + the signal
/// (130, 143, 129); SIGXFSZ is ignored, so a file-size limit (ulimit -f) is a write error like a
/// full disk (exit 4), not a crash.
#pragma once

namespace vdbmesh {

/// @brief Installs the handlers; call once at program start.
void installInterruptionHandlers();

namespace detail {

/// @brief Records `path` as an unfinished output; returns its slot (or -1 if all are taken:
/// then an interruption leaves that temporary behind, never a file under the final name).
int registerTemporary(const char* path);
void unregisterTemporary(int slot);

}  // namespace detail

}  // namespace vdbmesh
