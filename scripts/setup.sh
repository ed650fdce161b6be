#!/usr/bin/env bash
# Installs the Debian packages vdbmesh builds, tests and runs with, when they are missing.
# Idempotent and quiet when everything is there; needs root (or sudo) only to install.
# Usage: scripts/setup.sh [EXTRA_PACKAGE ...]   (scripts/bench.sh adds libvtk9-dev)
set -euo pipefail

packages=(
    cmake g++ make ninja-build pkg-config
    libopenvdb-dev libtbb-dev libboost-iostreams-dev libblosc-dev zlib1g-dev libimath-dev
    libinsighttoolkit5-dev
    libcli11-dev nlohmann-json3-dev libssl-dev libjemalloc-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    calculix-ccx
    python3-meshio python3-openvdb   # tests: independent readers of the .msh, .stl, .ply and .vdb outputs
    python3-nibabel             # tests: NIfTI geometry as nibabel reads it (the reference of read/nifti_geometry)
    clang libclang-rt-14-dev    # scripts/fuzz.sh: libFuzzer and its sanitizer runtimes
    clang-tidy                  # scripts/tidy_cli.sh: the CLI's function sizes
    clang-format                # scripts/format_check.sh: the layout of every C++ file
    dpkg-dev                    # scripts/tsan_tbb.sh: apt-get source unpacks with dpkg-source
    "$@"
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
