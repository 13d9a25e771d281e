#!/usr/bin/env bash
# Set up, build and pass the tests: what CI runs (.ci/run).
#   1. the default suite on the release build (everything but the [long]
#      validations; run those with: ctest --preset long);
#   2. the fast subset under AddressSanitizer + UBSan (scripts/asan-subset.sh,
#      on the clang build the fuzz targets share);
#   3. the libFuzzer smoke: every reader's target for RICECAL_FUZZ_SECONDS
#      (default 60) after replaying the inputs that once failed (scripts/fuzz.sh).
# A failure in any part fails the command. `scripts/test.sh release quick`
# runs part 1 only (the everyday check while editing).
#   scripts/test.sh [PRESET [quick]]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
mode="${2:-all}"
case "$mode" in all|quick) ;; *) echo "usage: scripts/test.sh [PRESET [quick]]" >&2; exit 2 ;; esac
start=$(date +%s)
scripts/setup.sh "$preset"
ctest --preset "$preset"
suite=$(date +%s)
echo "test: default suite ($preset) built and passed in $((suite - start)) s"
[ "$mode" = quick ] && exit 0
scripts/setup.sh fuzz
bash scripts/asan-subset.sh fuzz
RICECAL_FUZZ_NO_BUILD=1 bash scripts/fuzz.sh "${RICECAL_FUZZ_SECONDS:-60}"
echo "test: all parts passed in $(( $(date +%s) - start )) s (sanitizers and fuzzing $(( $(date +%s) - suite )) s)"
