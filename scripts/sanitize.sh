#!/usr/bin/env bash
# Builds sarcomere with AddressSanitizer (including LeakSanitizer) and
# UndefinedBehaviorSanitizer in a separate build directory and runs the whole
# test suite there. deal.II and the libraries below it are the uninstrumented
# release packages; the sanitizers instrument sarcomere_lib, the executable
# and the test programs.
#   scripts/sanitize.sh [BUILD_DIR]     (default build-sanitize)
# Prints how long the build and the tests took; fails if a test fails or if
# any sanitizer report was written (also by a `sarcomere` run inside a test).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$(pwd)
build=${1:-build-sanitize}
jobs=${JOBS:-$(nproc)}

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

# Every report goes to a file of its own in $logs (NAME.PID), so that a report
# of a `sarcomere` run through popen() by a test cannot go unnoticed.
mkdir -p "$build"
logs=$(cd "$build" && pwd)/sanitizer-reports
rm -rf "$logs"
mkdir -p "$logs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:log_path=$logs/asan"
export LSAN_OPTIONS="suppressions=$source_dir/scripts/lsan.supp:print_suppressions=0"
# UBSan ignores log_path next to ASan (GCC 12): its reports go to stderr, and
# abort_on_error makes a `sarcomere` run inside a test end by a signal, which
# no expected output has as its exit status; the outputs are searched below.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1"

# Ninja if there is one: it builds the test programs in parallel, where the
# Makefiles' top level builds one target after the other.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi

start=$SECONDS
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags"
cmake --build "$build" -j"$jobs"
# The test programs are EXCLUDE_FROM_ALL targets (deal.II's
# DEAL_II_PICKUP_TESTS) that ctest would build one by one; build them here so
# that the test time below is the time the tests run.
mapfile -t test_targets < <(cmake --build "$build" --target help |
  sed -n 's/^\(\.\.\. \)\{0,1\}\(tests\.[A-Za-z0-9_]*\.release\)\(: .*\)\{0,1\}$/\2/p')
if [ ${#test_targets[@]} -gt 0 ]; then
  cmake --build "$build" -j"$jobs" --target "${test_targets[@]}"
fi
# deal.II's run_test.cmake relinks a test program whose interrupt_guard.cc
# is in place (a test that has not finished yet) and restores a guard kept as
# interrupt_guard.cc_bck (a finished test) without rebuilding anything: mark
# the programs just built as finished, so that ctest does not link them again.
for guard in "$build"/tests/*/interrupt_guard.cc; do
  if [ -e "$guard" ]; then mv "$guard" "${guard}_bck"; fi
done
build_time=$((SECONDS - start))

# The sanitizer runtime must really be in what the tests run.
check_instrumented() {
  local libraries symbols
  libraries=$(ldd "$1")
  symbols=$(nm -D "$1")
  if ! grep -q libasan <<<"$libraries" || ! grep -q libubsan <<<"$libraries" ||
    ! grep -q __asan_init <<<"$symbols"; then
    echo "sanitize.sh: $1 is not instrumented" >&2
    exit 1
  fi
}
check_instrumented "$build/sarcomere"
check_instrumented "$build/libsarcomere_lib.so"
n_programs=0
while IFS= read -r program; do
  check_instrumented "$program"
  n_programs=$((n_programs + 1))
done < <(find "$build/tests" -type f -name '*.release' -perm -u+x)
echo "sanitize.sh: sarcomere, sarcomere_lib and $n_programs test programs are instrumented"

# A test whose output is up to date is not run again: remove the outputs.
rm -f "$build"/tests/*/output "$build"/tests/*/failing_output
start=$SECONDS
status=0
(cd "$build" && ctest -j"$jobs" --output-on-failure) || status=$?
test_time=$((SECONDS - start))

mapfile -t reports < <(
  find "$logs" -type f
  grep -lE "runtime error:|ERROR: (Address|Leak|UndefinedBehavior)Sanitizer" \
    "$build"/tests/*/output "$build"/tests/*/failing_output \
    "$build"/tests/*/stdout 2>/dev/null
)
if [ ${#reports[@]} -gt 0 ]; then
  for r in "${reports[@]}"; do
    echo "==== sanitizer report in $r"
    cat "$r"
  done
  status=1
fi

echo "sanitize.sh: build ${build_time} s, tests ${test_time} s"
if [ $status -ne 0 ]; then
  echo "sanitize.sh: FAILED (failing tests or sanitizer reports above)" >&2
fi
exit $status
