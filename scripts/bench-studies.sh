#!/usr/bin/env bash
# Benchmark of the article's four calibrations on the built-in DEM (not a test):
#   scripts/bench-studies.sh [JOBS] [OUTPUT_ROOT]
# Runs studies/bending-{primary,secondary,tertiary}.json and studies/threshing-45.json
# one after the other, nice'd, each with --jobs JOBS (default 2) into OUTPUT_ROOT/<name>
# (default results/bench), after clearing their run stores (a resumed study costs nothing,
# which is not what is measured). Prints the load before each, then per study: wall
# time, runs, how the time split (simulation / statistics / other), the calibrated
# parameters against the article's, and the verification error.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${1:-2}"
root="${2:-results/bench}"
ricecal=build/release/ricecal
[ -x "$ricecal" ] || { echo "bench: build first (cmake --build --preset release)" >&2; exit 2; }
mkdir -p "$root"
total_start=$(date +%s)
for name in bending-primary bending-secondary bending-tertiary threshing-45; do
  out="$root/$name"
  rm -rf "$out"
  echo "== $name (jobs $jobs; load: $(cut -d' ' -f1-3 /proc/loadavg))"
  start=$(date +%s)
  nice -n 10 "$ricecal" run "studies/$name.json" --jobs "$jobs" --output "$out" -q || echo "bench: $name exited $?"
  echo "   wall $(( $(date +%s) - start )) s"
  python3 - "$out/study-result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t, n = r["timing"], r["runs"]
print(f"   status {r['status']}; runs {n['executed']} executed, {n['from_store']} from the store")
print(f"   CPU {t.get('cpu_s', 0):.0f} s; wall {t['wall_s']:.0f} s = runner {t['runner_s']:.0f} s (simulation {t['simulation_s']:.0f} s summed over "
      f"{t['jobs']} jobs) + statistics {t['statistics_s']:.2f} s + other {t['other_s']:.2f} s")
for f in r["calibration"].get("factors", []):
    a = f" = {f['ratio_to_article']:.3g} x the article's {f['article']:.4g}" if "article" in f else ""
    role = "calibrated" if f["varied"] else ("held, no effect" if f["no_effect"] else "held")
    print(f"   {f['name']:8s} {f['value']:.4g} {f['unit']}{a} ({role})")
for s in r["stages"]:
    if s["kind"] == "verification":
        for q in s["responses"]:
            if "rel_error_pct" in q:
                print(f"   verification {q['name']} {q['mean']:.4g} vs measured {q['measured']:.4g}: "
                      f"{q['rel_error_pct']:.2f} %" + (f" ({q['rel_error_vs_target_pct']:.2f} % vs target {q['target']})"
                                                        if "rel_error_vs_target_pct" in q else ""))
PY
done
echo "== all four: $(( $(date +%s) - total_start )) s"
