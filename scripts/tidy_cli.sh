#!/usr/bin/env bash
# Checks cli/ with clang-tidy (cli/.clang-tidy): no function longer than 120 lines, so that the
# pipeline stays in the library. Fails, naming the function, when one is.
set -euo pipefail
cd "$(dirname "$0")/.."
tidy=$(command -v clang-tidy || command -v clang-tidy-14)
# The compile flags the CLI's files need; every other header is in /usr/include.
printf '%s\0' cli/*.cpp | xargs -0 -P "${VDBMESH_JOBS:-2}" -I{} "$tidy" --quiet {} -- \
    -std=c++17 -Iinclude -Icli -DVDBMESH_VERSION='"tidy"'
