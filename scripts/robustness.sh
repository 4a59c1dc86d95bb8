#!/usr/bin/env bash
# Runs the built-in campaigns with the host release build and writes docs/robustness.md from their outputs.
# Usage: [FUZZ_SECONDS=S] [CHIPMUNK_RUNS=N] scripts/robustness.sh [NOMINAL_RUNS [STRETCH_RUNS [DISPERSED_RUNS [FAULTS_RUNS]]]]
#   (default: each campaign's own run count; DISPERSED_RUNS applies to noise, wind, mass and dispersed;
#   CHIPMUNK_RUNS (default 200) to nominal and dispersed on the rigid-body plant; with FUZZ_SECONDS,
#   scripts/fuzz.sh runs each harness that long, two at a time, and the page gets its table)
# Outputs stay in build/robustness/<campaign>[-chipmunk]/ (rows.csv, summary.json, figures).
set -euo pipefail
cd "$(dirname "$0")/.."
nominal_runs=${1:-}
stretch_runs=${2:-}
dispersed_runs=${3:-}
faults_runs=${4:-}
cmake --preset host-release >&2
cmake --build --preset host-release --target rocketsim >&2
dirs=()
# run_campaign NAME PLANT RUNS (RUNS empty: the campaign's own count)
run_campaign() {
  local name=$1 plant=$2 count=$3 dir=build/robustness/$1 runs=()
  [ "$plant" != rk4 ] && dir="$dir-$plant"
  [ -n "$count" ] && runs=(--runs "$count")
  build/host-release/host_sim/rocketsim montecarlo --campaign "$name" --plant "$plant" "${runs[@]}" --seed 1 \
    --out "$dir" > /dev/null
  dirs+=("$dir")
}
run_campaign nominal rk4 "$nominal_runs"
run_campaign stretch rk4 "$stretch_runs"
for c in noise wind mass dispersed; do run_campaign "$c" rk4 "$dispersed_runs"; done
run_campaign faults rk4 "$faults_runs"
# On the rigid-body plant (Chipmunk2D).
run_campaign nominal chipmunk "${CHIPMUNK_RUNS:-200}"
run_campaign dispersed chipmunk "${CHIPMUNK_RUNS:-200}"
fuzz=()
if [ -n "${FUZZ_SECONDS:-}" ]; then
  scripts/fuzz.sh "$FUZZ_SECONDS" 2
  fuzz=(--fuzz build/fuzz/fuzz-summary.csv)
fi
scripts/robustness-report.py "${fuzz[@]}" "${dirs[@]}" > docs/robustness.md
echo "wrote docs/robustness.md" >&2
