#!/usr/bin/env bash
# The Debug check: builds sarcomere against deal.II's debug library
# (libdeal.ii.g), in which every Assert() of deal.II and of sarcomere runs
# (index bounds, matching vector sizes, valid iterators, ...), and runs a few
# fast tests that go through the mesh, the assembly, the tangent, the local
# BCS solve, the linear and nonlinear solvers and the output.
#   scripts/check_debug.sh [BUILD_DIR]     (default build-debug)
# Builds only the library, the executable and the test programs below (not
# the benchmarks nor the other tests), prints the build and test times and
# fails if a test fails (a failed assertion ends its program with a message
# naming the file and line).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-debug}
jobs=${JOBS:-$(nproc)}

# A few seconds each in Debug: the patch test (box, exact solution), the AD
# tangent against finite differences (with and without the BCS law), the
# objectivity of the stress and the BCS kernel's tangent and local solve
# (mesh_from_file, Problem 3 through the executable, took over 13 minutes).
# The scene tests (.prm)
# compare Newton iteration counts, which differ between Debug and Release
# round-off (beam_twitch_coarse: 2 instead of 3 in a step), so none is run.
tests=(patch_test tangent_and_objectivity bcs_law_robustness)

# Ninja if there is one: it builds the test programs in parallel, where the
# Makefiles' top level builds one target after the other.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi

start=$SECONDS
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Debug \
  -DSARCOMERE_UNITY_BUILD=OFF >/dev/null
# The test programs are EXCLUDE_FROM_ALL targets of deal.II's
# DEAL_II_PICKUP_TESTS, named tests.NAME.debug; a scene (NAME.prm) runs the
# executable.
targets=(sarcomere)
for t in "${tests[@]}"; do targets+=("tests.$t.debug"); done
cmake --build "$build" -j"$jobs" --target "${targets[@]}"
# deal.II's run_test.cmake relinks a test program whose interrupt_guard.cc
# is in place and restores one kept as interrupt_guard.cc_bck without
# rebuilding: mark the programs just built as finished.
for t in "${tests[@]}"; do
  guard="$build/tests/$t.debug/interrupt_guard.cc"
  if [ -e "$guard" ]; then mv "$guard" "${guard}_bck"; fi
done
build_time=$((SECONDS - start))

# A test whose output is up to date is not run again: remove the outputs.
names=$(IFS='|'; echo "${tests[*]}")
for t in "${tests[@]}"; do
  rm -f "$build/tests/$t.debug/output" "$build/tests/$t.debug/failing_output"
done
start=$SECONDS
status=0
(cd "$build" && ctest -j"$jobs" --output-on-failure -R "^tests/($names)\.debug\$") ||
  status=$?
test_time=$((SECONDS - start))

echo "check_debug.sh: build ${build_time} s, tests ${test_time} s"
if [ $status -ne 0 ]; then
  echo "check_debug.sh: FAILED (the output of the failing tests is above)" >&2
fi
exit $status
