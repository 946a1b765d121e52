#!/usr/bin/env bash
# The header check, a check of the build like the format check (CI runs
# both after the test suite): installs BUILD_DIR into a fresh prefix, checks
# that it holds every header of include/sarcomere unchanged, and compiles
# each header on its own, included twice and nothing else, without the
# precompiled header (target installed_headers; 62 translation units, about
# eight minutes on two cores without a compiler cache). A header that misses
# an include fails.
#   scripts/check_headers.sh [BUILD_DIR]     (default build, configured)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "check_headers.sh: $build is not a configured build directory" >&2
  exit 2
fi
cmake -DSOURCE_DIR="$PWD" -DBUILD_DIR="$(realpath "$build")" \
  -P cmake/check_headers.cmake
