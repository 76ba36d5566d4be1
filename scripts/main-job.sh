#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and validate the paper scenarios.
# (Once `bipednav run` lands this runs a paper scenario writing metrics and a video.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
./build/tools/bipednav check scenarios/paper_sim_static.yaml scenarios/paper_sim_dynamic.yaml \
  scenarios/paper_hw_static.yaml scenarios/paper_hw_dynamic.yaml
