#!/usr/bin/env bash
# Set up, build and run ricecal's main job on the embedded default study:
# reproduce and audit the seed article's statistics (studies/paper).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release
exec build/release/ricecal reproduce studies/paper "$@"
