#!/usr/bin/env bash
# Builds the installed oneTBB's own Debian source package with ThreadSanitizer into DIR
# (default build-tsan/tbb) and prints the directory holding its libtbb.so.12.
# Why: Debian's libtbb is not instrumented, so TSan cannot see the synchronisation between a
# parallel loop's spawn and its tasks, or between the tasks and the wait; a test run of the
# parallel stages against it reported ~1000 false races in TBB's, OpenVDB's and our code. The
# same version built with -fsanitize=thread, loaded through LD_LIBRARY_PATH (libopenvdb.so then
# uses it too), reports none, so the suppression file can stay empty.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(realpath -m "${1:-build-tsan/tbb}")

version=$(dpkg-query -W -f='${Version}' libtbb-dev)
source=$(dpkg-query -W -f='${source:Package}' libtbb-dev)
lib=$(find "$dir/build" -name 'libtbb.so.12' -print -quit 2>/dev/null || true)
if [ -n "$lib" ] && [ "$(cat "$dir/version" 2>/dev/null)" = "$version" ]; then
    dirname "$lib"
    exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if ! apt-get source --print-uris "$source=$version" >/dev/null 2>&1; then
    # The machine lists binary packages only: add Debian's source index for the same suite.
    . /etc/os-release
    $sudo tee /etc/apt/sources.list.d/vdbmesh-deb-src.sources >/dev/null <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: ${VERSION_CODENAME}
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    $sudo apt-get update -qq
fi
rm -rf "$dir" && mkdir -p "$dir"
(cd "$dir" && apt-get source -qq "$source=$version" >"$dir/source.log" 2>&1) ||
    { cat "$dir/source.log" >&2; echo "tsan_tbb: apt-get source $source=$version failed" >&2; exit 1; }
src=$(find "$dir" -mindepth 1 -maxdepth 1 -type d -print -quit)
{
    cmake -S "$src" -B "$dir/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_TEST=OFF \
        -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF -DTBB_SANITIZE=thread &&
        cmake --build "$dir/build" -j "${VDBMESH_JOBS:-2}"
} >"$dir/build.log" 2>&1 || { tail -30 "$dir/build.log" >&2; exit 1; }
echo "$version" >"$dir/version"
dirname "$(find "$dir/build" -name 'libtbb.so.12' -print -quit)"
