#!/usr/bin/env bash
# Deliberately refreshes tests/baselines/ from fresh runs of every scenario (after a change that
# is meant to move the metrics). Review the diff before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target bipednav scenario_regression
for f in scenarios/*.yaml; do
  ./build/tests/scenarios/scenario_regression --bipednav build/tools/bipednav --scenario "$f" \
    --baselines tests/baselines --out build/scenario_metrics --update
done
mkdir -p tests/baselines/pedestrians
for f in scenarios/pedestrians/*.yaml; do
  ./build/tests/scenarios/scenario_regression --bipednav build/tools/bipednav --scenario "$f" \
    --baselines tests/baselines/pedestrians --out build/scenario_metrics/pedestrians --update
done
