#!/usr/bin/env bash
# The fast subset of the test suite under AddressSanitizer + UBSan: base, doe,
# calibration and core unit tests, the command-line tests and the regression
# corpus of hostile inputs (tests/hostile/). A sanitizer report aborts the test
# that made it (-fno-sanitize-recover), so any report fails the run.
#
#   scripts/asan-subset.sh [asan|fuzz]
#     asan  GCC build in build/asan (default)
#     fuzz  clang-14 build in build/fuzz, the one the libFuzzer targets use
#           (scripts/fuzz.sh): CI builds the tree once under the sanitizers
#
# Prints the build and test durations.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-asan}"
case "$preset" in asan|fuzz) ;; *) echo "usage: scripts/asan-subset.sh [asan|fuzz]" >&2; exit 2 ;; esac
start=$(date +%s)
cmake --preset "$preset" >/dev/null
cmake --build "build/$preset" -j2 --target ricecal base_tests doe_tests calibration_tests core_tests
built=$(date +%s)
# The sims and paper tests run DEM scenes: minutes under the sanitizers, not a fast subset.
rc=0
ctest --preset "$preset" -L 'base_tests|doe_tests|calibration_tests|core_tests|hostile' || rc=1
ctest --preset "$preset" -R '^cli: ' || rc=1
done_at=$(date +%s)
echo "sanitizer subset ($preset): build $((built - start)) s, tests $((done_at - built)) s"
exit $rc
