#!/usr/bin/env bash
# A tiny sweep (two small rooms worlds x two seeds: four short runs) submitted to Slurm as a
# four-task job array (`bipednav sweep --slurm --shards 4 --wait`), and the same sweep run
# locally; the array must complete (every task's shard file holds its run) and the merged report
# must equal the local one: summary.json byte for byte, summary.md and index.html (embedded
# plots included) once the two sweep folders' names are set aside. Prints its timings.
# Usage: slurm_sweep_test.sh BIPEDNAV WORK_DIR
set -euo pipefail
BIPEDNAV=$1
WORK=$2

if ! command -v sbatch >/dev/null || ! timeout 5 scontrol ping 2>/dev/null | grep -q "is UP"; then
  echo "no Slurm cluster answers (bash scripts/slurm-local.sh up, as root)"
  [ -n "${CI:-}" ] && exit 1
  exit 77
fi

rm -rf "$WORK"
mkdir -p "$WORK"
cat > "$WORK/tiny.yaml" <<'YAML'
name: slurm_tiny
description: two small rooms worlds x two seeds
scenarios:
  - {generate: rooms, count: 2, seed: 1, difficulty: 0}
seeds: [1, 2]
YAML

t0=$(date +%s.%N)
"$BIPEDNAV" sweep "$WORK/tiny.yaml" --out "$WORK/array" --slurm --shards 4 --wait
t1=$(date +%s.%N)
for i in 1 2 3 4; do
  lines=$(wc -l < "$WORK/array/shards/results-$i-of-4.jsonl")
  [ "$lines" -eq 1 ] || { echo "array task $i recorded $lines runs, expected 1"; cat "$WORK/array/slurm/shard-$i.log"; exit 1; }
done
"$BIPEDNAV" sweep "$WORK/tiny.yaml" --out "$WORK/local" --jobs 2 --no-progress
t2=$(date +%s.%N)
"$BIPEDNAV" report "$WORK/array" --out "$WORK/report_array"
"$BIPEDNAV" report "$WORK/local" --out "$WORK/report_local"
t3=$(date +%s.%N)

cmp "$WORK/report_array/summary.json" "$WORK/report_local/summary.json"
for f in summary.md index.html; do
  diff <(sed "s#$WORK/array#SWEEP#g" "$WORK/report_array/$f") <(sed "s#$WORK/local#SWEEP#g" "$WORK/report_local/$f") >/dev/null ||
    { echo "$f differs between the merged array and the local sweep"; exit 1; }
done
runs=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['runs'])" "$WORK/report_array/summary.json")
[ "$runs" -eq 4 ] || { echo "the merged report counts $runs runs, expected 4"; exit 1; }
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" 'BEGIN {
  printf "slurm: 4-task array %.1f s, the same sweep locally (2 jobs) %.1f s, both reports %.1f s; reports equal\n", b - a, c - b, d - c }'
