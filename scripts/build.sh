#!/usr/bin/env bash
# Installs the Debian packages (idempotent), configures and builds bipednav in ./build (Release).
# BIPEDNAV_BENCHMARKS=OFF skips the benchmark programs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBIPEDNAV_BUILD_BENCHMARKS="${BIPEDNAV_BENCHMARKS:-ON}"
cmake --build build -j "$(nproc)"
