#!/usr/bin/env bash
# Checks that every C++ file of the repository is laid out as .clang-format says (clang-format
# --dry-run -Werror): a change that is not formatted fails, naming the file and the line.
# Usage: scripts/format_check.sh [--fix]   (--fix formats the files in place instead)
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format || command -v clang-format-14)
mode=(--dry-run -Werror)
[ "${1:-}" = "--fix" ] && mode=(-i)
git ls-files -z '*.cpp' '*.h' | xargs -0 "$format" "${mode[@]}"
