#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages; only those not yet installed), then configures and
# builds tribo in ./build. Safe to run again: a second run installs nothing and rebuilds only
# what changed. Run as root (or with sudo) on Debian 12.
# --sanitize: also configures and builds ./build-asan, the same programs and tests under
# AddressSanitizer and UndefinedBehaviorSanitizer (CMake option TRIBO_SANITIZE), for CI.
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    *) echo "bootstrap: unknown option $arg (known: --sanitize)" >&2; exit 2 ;;
  esac
done

packages=(
  cmake make g++                     # toolchain
  libsundials-dev                    # CVODE: single-contact ODEs with root finding
  libeigen3-dev                      # small vectors and linear algebra
  libgsl-dev                         # special functions, fits, random numbers, statistics
  libboost-test-dev                  # Boost.Test, run by ctest
  libboost-iostreams-dev libboost-filesystem-dev  # needed by gnuplot-iostream
  libgnuplot-iostream-dev gnuplot-nox             # plots (gnuplot-nox named so apt does not pick the Qt one)
  libcli11-dev                       # command-line parsing
  libtoml11-dev                      # case and material files
  libfmt-dev                         # number formatting
  liggghts libliggghts-dev           # LIGGGHTS: the MPI engine (tribo dem --engine liggghts) and the bench's reference
  openmpi-bin libopenmpi-dev         # MPI for it (mpiexec, the C++ compiler wrapper's libraries)
  python3                            # the layout checks run by ctest (tools/include-graph.py, tools/layout-check.py)
)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
if [ "$sanitize" = 1 ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DTRIBO_SANITIZE=ON
  cmake --build build-asan -j"$(nproc)"
fi
