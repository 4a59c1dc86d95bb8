#!/usr/bin/env bash
# Runs the built-in campaigns with the host release build and writes docs/robustness.md from their outputs.
# Usage: [FUZZ_SECONDS=S] [CHIPMUNK_RUNS=N] scripts/robustness.sh [NOMINAL_RUNS [STRETCH_RUNS [DISPERSED_RUNS [FAULTS_RUNS]]]]
#   (default: each campaign's own run count; with FUZZ_SECONDS, scripts/fuzz.sh runs each harness that
#   long, two at a time, and the page gets its table)
# Outputs stay in build/robustness/<campaign>/ (rows.csv, summary.json, figures).
set -euo pipefail
cd "$(dirname "$0")/.."
counts=("${1:-}" "${2:-}" "${3:-}" "${4:-}")
cmake --preset host-release >&2
cmake --build --preset host-release --target rocketsim >&2
dirs=()
i=0
for c in nominal stretch dispersed faults; do
  runs=()
  if [ -n "${counts[$i]}" ]; then runs=(--runs "${counts[$i]}"); fi
  i=$((i + 1))
  build/host-release/host_sim/rocketsim montecarlo --campaign "$c" "${runs[@]}" --seed 1 --out "build/robustness/$c" \
    > /dev/null
  dirs+=("build/robustness/$c")
done
# The nominal campaign again on the rigid-body plant (Chipmunk2D), CHIPMUNK_RUNS runs (default 200).
build/host-release/host_sim/rocketsim montecarlo --campaign nominal --plant chipmunk --runs "${CHIPMUNK_RUNS:-200}" \
  --seed 1 --out build/robustness/nominal-chipmunk > /dev/null
dirs+=("build/robustness/nominal-chipmunk")
fuzz=()
if [ -n "${FUZZ_SECONDS:-}" ]; then
  scripts/fuzz.sh "$FUZZ_SECONDS" 2
  fuzz=(--fuzz build/fuzz/fuzz-summary.csv)
fi
scripts/robustness-report.py "${fuzz[@]}" "${dirs[@]}" > docs/robustness.md
echo "wrote docs/robustness.md" >&2
