#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, then run the paper's dynamic-obstacle
# experiment (sim 2) closed-loop with LOAM, writing its metrics and a rendered video to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/tools/bipednav run scenarios/paper_sim_dynamic.yaml \
  --metrics out/paper_sim_dynamic.json --video out/paper_sim_dynamic.mp4
echo "main job: metrics in out/paper_sim_dynamic.json, video in out/paper_sim_dynamic.mp4"
