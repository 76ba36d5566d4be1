#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds everything and runs every test (unit, sim, scenario,
# install, foxglove, slurm). Extra arguments go to ctest, e.g. `scripts/test.sh -L unit`. Without
# arguments the sanitizer job follows (scripts/sanitize.sh: unit and sim under AddressSanitizer +
# UBSan in ./build-sanitize); BIPEDNAV_SANITIZER_JOB=0 skips it. Benchmarks are not built here
# (they are not tests; scripts/build.sh builds them for the main job).
set -euo pipefail
cd "$(dirname "$0")/.."
BIPEDNAV_BENCHMARKS=OFF bash scripts/build.sh
# The slurm label runs against a single-node Slurm cluster on this machine (as root): brought up
# for the tests and down afterwards, unless one was already up before.
if [ "$(id -u)" -eq 0 ] && ! bash scripts/slurm-local.sh status; then
  if bash scripts/slurm-local.sh up; then trap 'bash scripts/slurm-local.sh down' EXIT; fi
fi
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [ $# -eq 0 ] && [ "${BIPEDNAV_SANITIZER_JOB:-1}" != "0" ]; then
  bash scripts/sanitize.sh
fi
