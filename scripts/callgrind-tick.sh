#!/usr/bin/env bash
# Instructions per control tick (valgrind callgrind), a machine-independent regression figure
# (docs/performance.md). Runs the reference landing in closed loop (firmware RTI controller, RK4 plant,
# 50 Hz, restarted at touchdown) under callgrind with collection only inside the controller's step()
# (bench/callgrind_tick.cpp: CALLGRIND_TOGGLE_COLLECT around step(), one dump per tick) and prints
# the instructions per tick: median, p99, max, min. The controller runs without a clock, so the counts are
# the same on every run (--twice checks that).
#
# Usage: scripts/callgrind-tick.sh [--twice] [--json] [TICKS]   (default 1300 ticks = the reference landing to
#        touchdown at 26.2 s)
# Environment: BUILD_DIR (default build/host-release, configured with the host-release preset if missing).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build/host-release}
twice=0
json=0
ticks=1300
for a in "$@"; do
  case "$a" in
    --twice) twice=1 ;;
    --json) json=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *[!0-9]*|'') echo "callgrind-tick: bad argument '$a' (expected --twice, --json or a tick count)" >&2; exit 2 ;;
    *) ticks=$a ;;
  esac
done
command -v valgrind >/dev/null || { echo "callgrind-tick: valgrind not installed (scripts/install-deps.sh)" >&2; exit 2; }
if [ ! -f "$build/build.ninja" ]; then
  (cd "$root" && cmake --preset host-release >&2)
fi
cmake --build "$build" --target rocket_callgrind_tick >&2
exe="$build/bench/rocket_callgrind_tick"

count_once() {  # prints the per-tick instruction counts, one per line, in tick order
  local work
  work=$(mktemp -d)
  valgrind --tool=callgrind --collect-atstart=no --dump-instr=no --callgrind-out-file="$work/cg.out" \
    "$exe" "$ticks" >"$work/stdout" 2>"$work/valgrind.log" || {
      echo "callgrind-tick: valgrind run failed (log: $work/valgrind.log)" >&2; exit 1; }
  local n
  for ((n = 1; n <= ticks; ++n)); do
    [ -f "$work/cg.out.$n" ] || { echo "callgrind-tick: missing dump $work/cg.out.$n" >&2; exit 1; }
    awk '/^(summary|totals):/ {print $2; exit}' "$work/cg.out.$n"
  done
  rm -rf "$work"
}

stats() {  # stdin: counts; prints "median p99 max min n"
  sort -n | awk '{v[NR] = $1} END {
    n = NR; m = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2;
    i99 = int(0.99 * (n - 1)) + 1; printf "%d %d %d %d %d\n", m, v[i99], v[n], v[1], n }'
}

first=$(count_once)
read -r med p99 max min n <<<"$(stats <<<"$first")"
same=""
if [ "$twice" = 1 ]; then
  second=$(count_once)
  if [ "$first" = "$second" ]; then same=true; else same=false; fi
fi
if [ "$json" = 1 ]; then
  printf '{"ticks": %d, "instructions_per_tick": {"median": %d, "p99": %d, "max": %d, "min": %d}%s}\n' \
    "$n" "$med" "$p99" "$max" "$min" "${same:+, \"identical_second_run\": $same}"
else
  echo "callgrind: controller step() of the reference landing, $n ticks at 50 Hz"
  echo "instructions per tick: median $med  p99 $p99  max $max  min $min"
  [ -n "$same" ] && echo "second run identical: $same"
fi
[ "$same" != false ]
