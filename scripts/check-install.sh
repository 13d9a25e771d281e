#!/usr/bin/env bash
# Installs a built tree into a temporary prefix and builds core/examples/ as an
# outside project against it (find_package(ricecal), ricecal::core), then runs
# the example. Usage: scripts/check-install.sh [build_dir]  (default build/release)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$root/core/examples" -B "$work/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/examples" >/dev/null
# Five frames: the check is that the installed tree builds and runs, not the pour (minutes
# under the sanitizers).
"$work/examples/pour_on_beam" "$work/out" 5 >/dev/null
test -n "$(ls "$work/out")"
echo "check-install: core/examples built and ran against $work/prefix"
