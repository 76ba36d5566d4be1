#!/usr/bin/env bash
# The sanitizer job of CI: builds the `unit` and `sim` test programs (and the `bipednav` program
# they run) with AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -DBIPEDNAV_SANITIZE=
# address,undefined; -O1 as ASan recommends, and about 30 % less compile time than -O2) in
# ./build-sanitize and runs those two labels. Any sanitizer report fails the test that
# triggered it. Extra arguments go to ctest. Left to the normal build: the `scenario` label
# (minutes of simulation of the same code) and the one closed loop paced to the wall clock with
# LOAM (DigitClosedLoop.PaperScenarioReachesItsGoalThroughTheJsonApi: instrumented, the
# simulation falls behind the fake robot's clock and LOAM loses it; the Digit fault tests do run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  "${launcher[@]}" -DBIPEDNAV_SANITIZE=address,undefined -DBIPEDNAV_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-sanitize -j "$(nproc)" --target bipednav_tests_unit bipednav_tests_sim
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$PWD/cmake/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L 'unit|sim' \
  -E '^DigitClosedLoop\.PaperScenarioReachesItsGoalThroughTheJsonApi$' "$@"
