#!/usr/bin/env bash
# The performance figures of docs/performance.md, one command per figure group:
#
#   scripts/bench.sh micro      Google Benchmark kernels (bench/microbench/): model, RK4 sensitivities,
#                               Riccati factorization / solve, IPM iterations, QP, RTI prepare / feedback /
#                               tick, full SQP, in double and float; horizon sweep N = 10..200; Ipopt on the
#                               same OCP and states. Medians of REPS repetitions (default 5); writes
#                               OUT/micro.json and prints the summary tables (scripts/microbench_summary.py:
#                               per-IPM-iteration slope, flop rate, scaling exponent, Ipopt ratios)
#   scripts/bench.sh idle       rocketsim bench, TICKS ticks (default 3000) at RATE Hz (default 50), nothing
#                               else started: OUT/idle/{bench.csv,summary.json,*.png} + the text report
#   scripts/bench.sh loaded     the same with LOAD (default 2 = one per core) busy child processes: OUT/loaded/
#   scripts/bench.sh long       10^5 ticks at 50 Hz idle (33 min of flights back to back): OUT/long/
#   scripts/bench.sh callgrind  instructions per tick (scripts/callgrind-tick.sh --twice: the whole reference landing)
#   scripts/bench.sh all        micro, idle, loaded, callgrind (not long)
#
# Environment: BUILD_DIR (default build/host-release; configured with the host-release preset when missing),
# OUT (default build/bench-results), TICKS, RATE, LOAD, REPS, FILTER (--benchmark_filter regex, default all),
# BENCH_ARGS (extra rocketsim bench options, e.g. "--priority 80 --cpu 1").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build/host-release}
out=${OUT:-$root/build/bench-results}
ticks=${TICKS:-3000}
rate=${RATE:-50}
load=${LOAD:-2}
reps=${REPS:-5}
filter=${FILTER:-.}
py=/usr/bin/python3
group=${1:-}

configure() {
  if [ ! -f "$build/build.ninja" ]; then (cd "$root" && cmake --preset host-release >&2); fi
  cmake --build "$build" --target "$@" >&2
}

conditions() {
  echo "commit $(git -C "$root" log -1 --format=%h); uncommitted firmware files:" \
       "$(git -C "$root" status --short -- firmware | wc -l); loadavg $(cut -d' ' -f1-3 /proc/loadavg);" \
       "nproc $(nproc); $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)"
}

run_bench() {  # name, extra args...
  local name=$1
  shift
  configure rocketsim
  mkdir -p "$out/$name"
  echo "== bench $name: $(conditions)" >&2
  "$build/host_sim/rocketsim" bench --ticks "$ticks" --rate "$rate" --out "$out/$name" ${BENCH_ARGS:-} "$@" |
    tee "$out/$name/report.txt"
}

case "$group" in
  micro)
    configure rocket_microbench
    mkdir -p "$out"
    echo "== micro: $(conditions)" | tee "$out/micro-conditions.txt" >&2
    "$build/bench/microbench/rocket_microbench" --benchmark_filter="$filter" \
      --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
      --benchmark_out="$out/micro.json" --benchmark_out_format=json >&2
    "$py" "$root/scripts/microbench_summary.py" "$out/micro.json" | tee "$out/micro-summary.md"
    "$py" "$root/scripts/microbench_summary.py" --cpu "$out/micro.json" >"$out/micro-summary-cpu.md"
    ;;
  idle) run_bench idle ;;
  loaded) run_bench loaded --load "$load" ;;
  long) ticks=100000 rate=50 run_bench long ;;
  callgrind) BUILD_DIR=$build "$root/scripts/callgrind-tick.sh" --twice ;;
  all)
    "$0" micro
    "$0" idle
    "$0" loaded
    "$0" callgrind
    "$py" "$root/scripts/plots/plot_bench.py" "$out/idle" --compare "$out/loaded" --labels idle,loaded \
      --out "$out" --quiet
    ;;
  *)
    sed -n '2,20p' "$0" >&2
    exit 2
    ;;
esac
