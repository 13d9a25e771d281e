#!/usr/bin/env bash
# Set up, build and run the default test suite (everything but the [long]
# validations; run those with: ctest --preset long).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/setup.sh "$preset"
ctest --preset "$preset"
