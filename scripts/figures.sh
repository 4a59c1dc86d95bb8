#!/usr/bin/env bash
# Writes docs/figures.md, the one page of current figures: flies the reference landing (rti, RK4 plant) and
# the seed paper's formulation (paper), solves the open-loop fuel-optimal reference, runs the Monte Carlo
# campaigns, the verification against Ipopt (samples, then the closed loop against Ipopt every tick), the
# full-mode SQP cold starts and the performance groups of docs/performance.md (instructions per tick, the
# microbenchmarks, the real-time loop idle), saves each run's JSON (or text) in OUT_DIR and renders the page
# from them with scripts/figures.py (so no figure is typed by hand). The landings' plots go to docs/figures/.
# The whole run takes about 30 minutes on 2 cores; start it on an otherwise idle machine (the page records
# the load average).
#
# Usage: scripts/figures.sh [--quick]
#   --quick   the two landings and the fuel-optimal reference only (seconds); the page says what it skipped
# Environment: ROCKETSIM=path  use this rocketsim and skip the build (the performance groups still run
#                              scripts/bench.sh and scripts/callgrind-tick.sh on build/host-release)
#              RUNS=N          runs per campaign (default 200)
#              OUT_DIR=dir     where the raw results go (default build/host-release/figures; not committed)
#              PYTHON=path     python3 with matplotlib (default /usr/bin/python3)
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "figures: unknown argument '$a' (expected --quick)" >&2; exit 2 ;;
  esac
done

build=build/host-release
if [ -z "${ROCKETSIM:-}" ]; then
  scripts/install-deps.sh host
  cmake --preset host-release >/dev/null
  cmake --build --preset host-release --target rocketsim full_sqp_cold_starts rocket_microbench \
    rocket_callgrind_tick
  ROCKETSIM=$build/host_sim/rocketsim
fi
PYTHON=${PYTHON:-/usr/bin/python3}
RUNS=${RUNS:-200}
OUT_DIR=${OUT_DIR:-$build/figures}
mkdir -p "$OUT_DIR" docs/figures
rm -f "$OUT_DIR"/*.json "$OUT_DIR"/*.txt "$OUT_DIR"/*.md

# What the machine was doing: figures of time are only comparable within one run of this script.
{
  echo "{"
  echo "  \"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\","
  echo "  \"revision\": \"$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo '+changes')\","
  echo "  \"cpu\": \"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')\","
  echo "  \"cores\": $(nproc),"
  echo "  \"loadavg_start\": \"$(cut -d' ' -f1-3 /proc/loadavg)\","
  echo "  \"runs\": $RUNS,"
  echo "  \"quick\": $([ $quick = 1 ] && echo true || echo false)"
  echo "}"
} > "$OUT_DIR/machine.json"

echo "figures: reference landing" >&2
"$ROCKETSIM" simulate --json --quiet --out "$OUT_DIR/landing" > "$OUT_DIR/landing.json"
for f in trajectory panels; do  # (solve_time.png: wall clock, differs per run)
  [ -f "$OUT_DIR/landing/$f.png" ] && cp "$OUT_DIR/landing/$f.png" "docs/figures/landing-$f.png"
done
echo "figures: the seed paper's formulation" >&2
"$ROCKETSIM" simulate --controller paper --json --quiet --out "$OUT_DIR/paper" > "$OUT_DIR/paper.json"
for f in trajectory panels; do
  [ -f "$OUT_DIR/paper/$f.png" ] && cp "$OUT_DIR/paper/$f.png" "docs/figures/paper-$f.png"
done
echo "figures: fuel-optimal reference" >&2
"$ROCKETSIM" optimal --json --quiet > "$OUT_DIR/optimal.json"

if [ $quick = 0 ]; then
  # stretch-random: the stretch box without its corners and the reference start (uniform random starts; the
  # corners, 300 m up and falling at 40 m/s, are in the built-in campaign)
  "$ROCKETSIM" montecarlo --campaign stretch --print-campaign |
    sed -e 's/^name = .*/name = "stretch-random"/' -e '/^\[initial\]/a reference = false\ncorners = false' \
    > "$OUT_DIR/stretch-random.toml"
  for c in nominal stretch stretch-random noise mass wind; do
    campaign=$c
    [ "$c" = stretch-random ] && campaign=$OUT_DIR/stretch-random.toml
    echo "figures: campaign $c ($RUNS runs)" >&2
    "$ROCKETSIM" montecarlo --campaign "$campaign" --runs "$RUNS" --jobs "$(nproc)" --json --quiet \
      --out "$OUT_DIR/campaign-$c" > "$OUT_DIR/campaign-$c.json"
  done
  echo "figures: verification against Ipopt" >&2
  "$ROCKETSIM" verify --json --quiet > "$OUT_DIR/verify.json"
  echo "figures: full-mode SQP cold starts" >&2
  "$build/bench/full_sqp_cold_starts" 200 7 200 > "$OUT_DIR/full_sqp_cold_starts.txt"
  echo "figures: closed loop against Ipopt every tick (about 10 minutes)" >&2
  "$ROCKETSIM" verify --samples 1 --random 0 --closed-loop --json --quiet > "$OUT_DIR/verify-closed-loop.json"
  # Performance (docs/performance.md): one group at a time, nothing else of this script running.
  echo "figures: instructions per tick (callgrind, twice)" >&2
  BUILD_DIR=$build scripts/callgrind-tick.sh --twice --json > "$OUT_DIR/callgrind.json"
  echo "figures: microbenchmarks" >&2
  BUILD_DIR=$build OUT=$OUT_DIR/bench REPS=5 scripts/bench.sh micro > /dev/null 2>&1
  "$PYTHON" scripts/microbench_summary.py --json "$OUT_DIR/micro.json" "$OUT_DIR/bench/micro.json" > /dev/null
  echo "figures: real-time loop, idle (3000 ticks at 50 Hz)" >&2
  BUILD_DIR=$build OUT=$OUT_DIR/bench TICKS=3000 RATE=50 scripts/bench.sh idle > /dev/null 2>&1
  cp "$OUT_DIR/bench/idle/summary.json" "$OUT_DIR/bench-idle.json"
fi

"$PYTHON" scripts/figures.py "$OUT_DIR" --out docs/figures.md
echo "figures: wrote docs/figures.md" >&2
