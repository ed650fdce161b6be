#!/usr/bin/env bash
# Checks cli/ with clang-tidy (cli/.clang-tidy): no function longer than 120 lines, so that the
# pipeline stays in the library. Fails, naming the function, when one is.
set -euo pipefail
cd "$(dirname "$0")/.."
tidy=$(command -v clang-tidy || command -v clang-tidy-14)
# The compile flags the CLI's files need; every other header is in /usr/include.
# clang-tidy counts the warnings it suppressed in system headers ("N warnings generated.") on
# stderr even with --quiet: those lines are dropped, anything else it says is kept.
printf '%s\0' cli/*.cpp | xargs -0 -P "${VDBMESH_JOBS:-2}" -I{} "$tidy" --quiet {} -- \
    -std=c++17 -Iinclude -Icli -DVDBMESH_VERSION='"tidy"' \
    2> >(grep -Ev '^[0-9]+ warnings? generated\.$' >&2)
