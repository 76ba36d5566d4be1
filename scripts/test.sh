#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds everything and runs every test (unit, sim, scenario).
# Extra arguments go to ctest, e.g. `scripts/test.sh -L unit`. Without arguments the sanitizer
# job follows (scripts/sanitize.sh: unit and sim under AddressSanitizer + UBSan in
# ./build-sanitize); BIPEDNAV_SANITIZER_JOB=0 skips it. Benchmarks are not built here (they are
# not tests; scripts/build.sh builds them for the main job).
set -euo pipefail
cd "$(dirname "$0")/.."
BIPEDNAV_BENCHMARKS=OFF bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [ $# -eq 0 ] && [ "${BIPEDNAV_SANITIZER_JOB:-1}" != "0" ]; then
  bash scripts/sanitize.sh
fi
