#!/usr/bin/env bash
# Fuzzes the targets of fuzz/ with libFuzzer (Debian's clang 14, AddressSanitizer + UBSan), each
# for MINUTES minutes, starting from the committed corpus fuzz/corpus/<target>/, the crash
# regressions fuzz/regressions/<target>/ and the target's seed directories (scenarios/ and the
# malformed-file tests for the scenario loader).
#
#   scripts/fuzz.sh [--minutes N] [--merge] [TARGET ...]     (default: 5 minutes, every target)
#
# --merge  minimises what was found into fuzz/corpus/<target>/ (commit it: ctest replays it).
# Prints the executions per target. A crash, leak, hang (> 5 s for one input), out-of-memory or a
# FUZZ_CHECK failure is saved under build-fuzz/findings/<target>/ and the script exits 1: copy the
# input into fuzz/regressions/<target>/ (the replay test then keeps it fixed) and fix the bug.
set -euo pipefail
cd "$(dirname "$0")/.."

minutes=5
merge=0
wanted=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --merge) merge=1; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) wanted+=("$1"); shift ;;
  esac
done

bash scripts/install-deps.sh --fuzz
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" \
  -DBIPEDNAV_FUZZ=ON -DBIPEDNAV_BUILD_TESTS=OFF -DBIPEDNAV_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-fuzz --target bipednav_fuzz_targets -j "$(nproc)"

summary=()
status=0
while IFS='|' read -r name corpus regressions dict seeds; do
  case "$name" in '#'*|'') continue ;; esac
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " == *" $name "* ]]; then continue; fi
  work="build-fuzz/corpus/$name"
  findings="build-fuzz/findings/$name"
  mkdir -p "$work" "$findings" "$corpus"
  inputs=("$work" "$corpus")
  [ -d "$regressions" ] && inputs+=("$regressions")
  IFS=',' read -r -a seed_dirs <<< "$seeds"
  for s in "${seed_dirs[@]}"; do [ -n "$s" ] && inputs+=("$s"); done
  args=(-max_total_time=$((minutes * 60)) -timeout=5 -rss_limit_mb=2048 -max_len=16384
        -print_final_stats=1 -artifact_prefix="$findings/")
  [ -n "$dict" ] && args+=(-dict="$dict")
  log="build-fuzz/$name.log"
  echo "fuzz: $name for $minutes min (log $log)"
  set +e
  "build-fuzz/fuzz/fuzz_$name" "${args[@]}" "${inputs[@]}" > "$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  found=$(find "$findings" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "fuzz: $name FAILED (exit $rc): see $log and $findings/"
  fi
  if [ "$merge" -eq 1 ]; then
    "build-fuzz/fuzz/fuzz_$name" -merge=1 -timeout=5 -rss_limit_mb=2048 -max_len=16384 "$corpus" "$work" \
      > "build-fuzz/$name.merge.log" 2>&1
  fi
  summary+=("$(printf '%-20s %12s executions  %3d findings  corpus %d files' "$name" "${execs:-?}" "$found" \
    "$(find "$corpus" -type f | wc -l)")")
done < build-fuzz/fuzz/targets.txt

printf '%s\n' "${summary[@]}"
exit "$status"
