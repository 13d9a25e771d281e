#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (one per reader) under AddressSanitizer +
# UBSan, each for SECONDS, after replaying the inputs that once crashed it
# (fuzz/regression/<target>/). Builds the "fuzz" preset (clang-14) first.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#     SECONDS_PER_TARGET  60 (the CI smoke); 600 or more for a long run
#     TARGET              analyze_file_fuzz design_args_fuzz measurements_fuzz
#                         result_fuzz sim_settings_fuzz study_fuzz (default: all)
#
# Each target starts from a seed corpus made from the tree (studies/,
# tests/golden/, tests/data/, tests/hostile/, fuzz/corpus/) in
# build/fuzz/work/<target>/. A crash, a hang (> 10 s on one input), an
# allocation above 2 GB, a leak or a sanitizer report stops the target, keeps
# the input in build/fuzz/work/<target>/artifacts/ and makes the script exit 1:
# add the input to fuzz/regression/<target>/ with the fix. One line per target
# reports executions, seconds and the corpus size. The runs are niced (the
# machine is shared).
set -uo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
all=(analyze_file_fuzz design_args_fuzz measurements_fuzz result_fuzz sim_settings_fuzz study_fuzz)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

if [ -z "${RICECAL_FUZZ_NO_BUILD:-}" ]; then
  cmake --preset fuzz >/dev/null || exit 2
  cmake --build build/fuzz -j2 --target "${targets[@]}" >/dev/null || exit 2
fi

# seed DIR: the seed corpus of one target.
seed() {
  local t="$1" dir="$2" f i
  mkdir -p "$dir"
  case "$t" in
    analyze_file_fuzz)
      cp studies/paper/*.json tests/data/*.json tests/data/bad/*.json "$dir"/ 2>/dev/null
      for f in tests/hostile/analyze/*.json; do [[ $f == */result-* ]] || cp "$f" "$dir"/; done ;;
    result_fuzz)
      cp tests/golden/*.json tests/data/perturbed_*.json tests/hostile/analyze/result-*.json "$dir"/ ;;
    study_fuzz)
      cp studies/*.json tests/data/studies/*.json tests/data/studies/bad/*.json tests/hostile/study/*.json "$dir"/
      for f in studies/*/study.json; do cp "$f" "$dir/$(basename "$(dirname "$f")").json"; done ;;
    measurements_fuzz)
      for f in calibration/diagnosis/testdata/*.json; do cp "$f" "$dir"/; done
      # CSV inputs carry a leading ',' (the target's switch to the CSV reader).
      for f in calibration/diagnosis/testdata/*.csv; do { printf ','; cat "$f"; } > "$dir/$(basename "$f")"; done ;;
    sim_settings_fuzz)
      # The first byte picks the test: '0' bending, '1' plant, '2' shear, '3'..'5' the stacks, '6' tensile, '7' threshing.
      i=0
      for name in bending plant shear stack-grain-grain stack-grain-stalk stack-stalk-stalk tensile threshing; do
        for f in studies/sims/"${name%%-*}"*.json tests/hostile/sims/"${name%%-*}"*.json; do
          [ -f "$f" ] && { printf '%s' "$i"; cat "$f"; } > "$dir/$i-$(basename "$f")"
        done
        i=$((i + 1))
      done ;;
    design_args_fuzz)
      cp fuzz/corpus/design_args/* "$dir"/ ;;
  esac
}

failed=0
for t in "${targets[@]}"; do
  # Absolute paths: design_args_fuzz works in a temporary folder of its own.
  bin=$PWD/build/fuzz/fuzz/$t
  work=$PWD/build/fuzz/work/$t
  mkdir -p "$work/artifacts"
  [ -d "$work/corpus" ] || seed "$t" "$work/corpus"
  if [ -d "fuzz/regression/$t" ] && [ -n "$(ls -A "fuzz/regression/$t")" ]; then
    if ! nice -n 10 "$bin" -timeout=10 -rss_limit_mb=2048 "$PWD/fuzz/regression/$t"/* >"$work/regression.log" 2>&1; then
      echo "$t: a regression input fails again (see $work/regression.log)"
      failed=1
      continue
    fi
  fi
  start=$(date +%s)
  nice -n 10 "$bin" "$work/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" >"$work/fuzz.log" 2>&1
  rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/fuzz.log" | tail -1 | grep -o '[0-9]*$')
  found=$(ls "$work/artifacts" | wc -l)
  echo "$t: ${execs:-?} executions in ${took} s, corpus $(ls "$work/corpus" | wc -l) inputs, exit $rc, $found artifacts"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    grep -m3 -E 'ERROR|SUMMARY|not a ricecal::Error|bad_alloc' "$work/fuzz.log"
  fi
done
exit $failed
