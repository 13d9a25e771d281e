#!/usr/bin/env bash
# The fast subset of the test suite under AddressSanitizer + UBSan (preset
# "asan", GCC): base, doe, calibration and core unit tests, the command-line
# tests and the regression corpus of hostile inputs (tests/hostile/). A
# sanitizer report aborts the test that made it (-fno-sanitize-recover), so
# any report fails the run. For CI: bash scripts/asan-subset.sh
# Prints the build and test durations.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build --preset asan -j2 --target ricecal base_tests doe_tests calibration_tests core_tests
built=$(date +%s)
# The sims and paper tests run DEM scenes: minutes under the sanitizers, not a fast subset.
rc=0
ctest --preset asan -L 'base_tests|doe_tests|calibration_tests|core_tests|hostile' || rc=1
ctest --preset asan -R '^cli: ' || rc=1
done_at=$(date +%s)
echo "asan subset: build $((built - start)) s, tests $((done_at - built)) s"
exit $rc
