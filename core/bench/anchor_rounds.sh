#!/bin/bash
# Back-to-back rounds of the dense-bed benchmark against its LIGGGHTS anchor
# (core/bench/README.md): per round LIGGGHTS 1 rank, ricecal 1 thread at the
# default skin and at 0.1 mm, and at the default skin with the LIGGGHTS contact
# limits (core_bench ... liggghts-limits: spring-only Coulomb limit, tensile
# normal force kept; its state_digest must stay 747dec2b30ebff3e), then the
# same on LIGGGHTS 2 ranks / ricecal 2 threads. Prints seconds of the 10 000
# timed steps; ratios are LIGGGHTS / ricecal of the same round. Measures only
# (never part of the tests).
#   usage: core/bench/anchor_rounds.sh [ROUNDS] [RICECAL] [ANCHOR_DIR] [CACHE_DIR]
# ANCHOR_DIR holds ../shared/bench/* and settled_random.restart (run
# liggghts_pour_random_settle.in there once). CACHE_DIR holds ricecal's poured
# beds (default: bench_cache/ beside RICECAL; _v1 with the LIGGGHTS limits,
# _v2 with the defaults; poured on first use, ~5 min each). core_bench is
# taken from core/ beside RICECAL.
set -eu
rounds=${1:-3}
ricecal=${2:-build/release/ricecal}
anchor=${3:-/tmp/anchor}
ricecal=$(readlink -f "$ricecal")
cache=$(readlink -f "${4:-$(dirname "$ricecal")/bench_cache}")
core_bench=$(dirname "$ricecal")/core/core_bench
cd "$anchor"
show() {
  python3 -c "import json,sys; d=json.loads(sys.stdin.read().strip().splitlines()[-1]); print('ricecal', d['threads'], 'thread(s) skin', d['skin_m']*1e3, 'mm' + sys.argv[1] + ': wall', round(d['wall_seconds'], 2), 's, cpu', round(d['cpu_seconds'], 2), 's,', round(d['particle_steps_per_s']/1e6, 3), 'e6 particle-steps/s,', d['bytes_per_sphere'], 'B/sphere, digest', d['state_digest'])" "${1:-}"
}
for round in $(seq "$rounds"); do
  for n in 1 2; do
    echo "== round $round, $n thread(s)/rank(s), $(date +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
    if [ "$n" = 1 ]; then
      liggghts -in liggghts_dense_random_bed.in 2>&1 | grep -E "Loop time" | sed 's/ for 10000.*//;s/^/liggghts 1 rank: /'
    else
      mpirun --allow-run-as-root -np 2 liggghts -in liggghts_dense_random_bed_2ranks.in 2>&1 | grep -E "Loop time" | sed 's/ for 10000.*//;s/^/liggghts 2 ranks: /'
    fi
    "$ricecal" bench dense-bed --threads "$n" --cache "$cache" --json | show
    "$ricecal" bench dense-bed --threads "$n" --cache "$cache" --skin-mm 0.1 --json | show
    "$core_bench" dense-bed "$n" "$cache" 10000 0 liggghts-limits | show " LIGGGHTS limits"
  done
done
