#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds everything and runs every test (unit, sim, scenario).
# Extra arguments go to ctest, e.g. `scripts/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
