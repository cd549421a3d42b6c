#!/usr/bin/env bash
# Set up, build and run the whole test suite, as CI does:
#   1. install packages and build Release with warnings as errors; run every CTest test
#      (unit, integration and the closed-loop `regression` label);
#   2. build again with AddressSanitizer + UndefinedBehaviorSanitizer and run the unit and
#      integration tests under them (the regression gates are skipped there: they measure
#      success rates, not memory errors, and would take too long instrumented);
#   3. build the libFuzzer targets with clang and run them for 85 s in all.
# Any sanitizer report aborts the test that caused it, which fails the run.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)

bash "$here/tools/setup.sh" --werror
ctest --test-dir "$here/build" -j "$jobs" --output-on-failure --timeout 900 -LE regression
# The gates one at a time: each runs its episodes on two threads itself, and two gates side by
# side on two cores would double each one's wall time (the corridor maze's 20 episodes take
# about 9 minutes alone).
ctest --test-dir "$here/build" -j 1 --output-on-failure --timeout 2400 -L regression

bash "$here/tools/setup.sh" --werror --sanitize
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Mesa's and MuJoCo's own allocations outlive our objects by design; suppress only those.
export LSAN_OPTIONS="suppressions=$here/tools/lsan.supp:print_suppressions=0"
ctest --test-dir "$here/build-asan" -j "$jobs" --output-on-failure --timeout 900 -LE regression

# 3. libFuzzer targets (fuzz/, built with clang), under ASan/UBSan, from a copy of the
#    committed seed corpus (fuzz/corpus/NAME), so what a run finds never lands in the repository;
#    a crash leaves its input in build-fuzz/ (commit it to the corpus as a regression case).
cmake -S "$here/fuzz" -B "$here/build-fuzz" -G Ninja -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$here/build-fuzz" -j "$jobs"
#    Seconds per target (85 s in all): the world loader compiles MJCF and searches a lattice
#    per input, so it gets the most time.
for run in results_reader:20 trace_reader:20 world_loader:45; do
  target=${run%%:*}
  work=$(mktemp -d)
  cp -r "$here/fuzz/corpus/$target/." "$work/"
  "$here/build-fuzz/${target}_fuzz" -max_total_time="${run##*:}" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$here/build-fuzz/${target}-" "$work"
  rm -rf "$work"
done
echo "test.sh: all tests passed (Release, ASan/UBSan and the fuzz targets)"
