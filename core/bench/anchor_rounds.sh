#!/bin/bash
# Back-to-back rounds of the dense-bed benchmark against its LIGGGHTS anchor
# (core/bench/README.md): per round LIGGGHTS 1 rank, ricecal 1 thread at the
# default skin and at 0.1 mm, LIGGGHTS 2 ranks, ricecal 2 threads at both skins.
# Prints seconds of the 10 000 timed steps; ratios are LIGGGHTS / ricecal of the
# same round. Measures only (never part of the tests).
#   usage: core/bench/anchor_rounds.sh [ROUNDS] [RICECAL] [ANCHOR_DIR]
# ANCHOR_DIR holds ../shared/bench/* and settled_random.restart (run
# liggghts_pour_random_settle.in there once).
set -eu
rounds=${1:-3}
ricecal=${2:-build/release/ricecal}
anchor=${3:-/tmp/anchor}
ricecal=$(readlink -f "$ricecal")
cd "$anchor"
show() {
  python3 -c "import json,sys; d=json.load(sys.stdin); print('ricecal', d['threads'], 'thread(s) skin', d['skin_m']*1e3, 'mm: wall', round(d['wall_seconds'], 2), 's, cpu', round(d['cpu_seconds'], 2), 's,', round(d['particle_steps_per_s']/1e6, 3), 'e6 particle-steps/s,', d['bytes_per_sphere'], 'B/sphere')"
}
for round in $(seq "$rounds"); do
  echo "== round $round $(date +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
  liggghts -in liggghts_dense_random_bed.in 2>&1 | grep -E "Loop time" | sed 's/ for 10000.*//;s/^/liggghts 1 rank: /'
  "$ricecal" bench dense-bed --threads 1 --json | show
  "$ricecal" bench dense-bed --threads 1 --skin-mm 0.1 --json | show
  mpirun --allow-run-as-root -np 2 liggghts -in liggghts_dense_random_bed_2ranks.in 2>&1 | grep -E "Loop time" | sed 's/ for 10000.*//;s/^/liggghts 2 ranks: /'
  "$ricecal" bench dense-bed --threads 2 --json | show
  "$ricecal" bench dense-bed --threads 2 --skin-mm 0.1 --json | show
done
