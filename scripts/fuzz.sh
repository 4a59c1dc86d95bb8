#!/usr/bin/env bash
# Builds the libFuzzer harnesses (preset fuzz, clang + ASan + UBSan) and runs each for a bounded time on a
# copy of its seed corpus (tests/fuzz/corpus/<name>; new inputs stay in build/fuzz/corpus-<name>).
# Usage: scripts/fuzz.sh [SECONDS_EACH] [JOBS] [HARNESS...]
#   (default 60 s each, the harnesses two at a time; HARNESS: frame_decoder, scenario, campaign; default all)
# Exit non-zero on any finding (the crashing input is saved in build/fuzz/ as crash-*). Each harness's
# executions, time and result go to build/fuzz/fuzz-NAME.csv, and the latest of each harness to
# build/fuzz/fuzz-summary.csv (scripts/robustness-report.py reads it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
jobs=${2:-2}
all=(frame_decoder scenario campaign)
harnesses=("${@:3}")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
scripts/install-deps.sh fuzz
cmake --preset fuzz >&2
cmake --build --preset fuzz --target "${all[@]/#/fuzz_}" >&2
run_one() {
  local name=$1 seconds=$2
  local corpus=build/fuzz/corpus-$name
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  local rc=0
  (cd build/fuzz && ./tests/fuzz/fuzz_"$name" -max_total_time="$seconds" -print_final_stats=1 \
     -artifact_prefix=crash-"$name"- "corpus-$name" > "fuzz-$name.log" 2>&1) || rc=$?
  grep -E "stat::number_of_executed_units|ERROR|SUMMARY" "build/fuzz/fuzz-$name.log" | sed "s/^/fuzz_$name: /" >&2
  local execs
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "build/fuzz/fuzz-$name.log")
  echo "$name,${execs:-0},$seconds,$([ "$rc" -eq 0 ] && echo 0 || echo 1)" > "build/fuzz/fuzz-$name.csv"
  return "$rc"
}
export -f run_one
status=0
printf '%s\n' "${harnesses[@]}" | xargs -P "$jobs" -I{} bash -c "run_one {} $seconds" || status=$?
{ echo "harness,executions,seconds,findings"
  for name in "${all[@]}"; do cat "build/fuzz/fuzz-$name.csv" 2>/dev/null || true; done; } > build/fuzz/fuzz-summary.csv
exit "$status"
