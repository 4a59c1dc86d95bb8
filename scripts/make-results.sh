#!/usr/bin/env bash
# Reproduces the figures of docs/results.md: builds rocketsim (host-release preset, as scripts/land.sh does),
# flies the built-in reference landing with the rti and paper controllers, and with ipopt when this build
# provides it (probed at run time), and writes the PNGs and each run's summary.json to docs/results/.
#
# Usage: scripts/make-results.sh
# Environment: ROCKETSIM=path  use this rocketsim and skip the build
#              PYTHON=path     python3 with matplotlib (default /usr/bin/python3)
#              RUNS_DIR=dir    where the full run directories (log.csv, ~0.5 MB each) go
#                              (default build/host-release/results-runs; not committed)
#              CONTROLLERS="rti paper"  fly only these (default: rti paper, plus ipopt when available;
#                              an ipopt landing solves one full NLP per tick and takes tens of minutes)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ -z "${ROCKETSIM:-}" ]; then
  scripts/install-deps.sh host
  cmake --preset host-release >/dev/null
  cmake --build --preset host-release --target rocketsim
  ROCKETSIM=build/host-release/host_sim/rocketsim
fi
PYTHON=${PYTHON:-/usr/bin/python3}
RUNS_DIR=${RUNS_DIR:-build/host-release/results-runs}
plot=scripts/plots/plot_run.py
results=docs/results

if ! "$PYTHON" -c "import matplotlib, numpy" 2>/dev/null; then
  echo "make-results: $PYTHON has no matplotlib (scripts/install-deps.sh host installs python3-matplotlib)" >&2
  exit 1
fi

if [ -n "${CONTROLLERS:-}" ]; then
  read -r -a controllers <<<"$CONTROLLERS"
else
  controllers=(rti paper)
  # ipopt: only when this build provides it (exit 4 = not implemented, 2 = unknown name).
  if "$ROCKETSIM" simulate --controller ipopt --t-max 0.02 --quiet --json >/dev/null 2>&1; then
    controllers+=(ipopt)
  else
    echo "make-results: controller ipopt is not available in this build; skipping it" >&2
  fi
fi

mkdir -p "$RUNS_DIR" "$results"
for c in "${controllers[@]}"; do
  echo "make-results: simulate --controller $c" >&2
  rm -rf "${RUNS_DIR:?}/$c"
  "$ROCKETSIM" simulate --controller "$c" --quiet --out "$RUNS_DIR/$c" >"$RUNS_DIR/$c.txt"
  cat "$RUNS_DIR/$c.txt" >&2
  cp "$RUNS_DIR/$c/summary.json" "$results/$c-summary.json"
  "$PYTHON" -B "$plot" "$RUNS_DIR/$c" --out "$results" --prefix "$c-"
done

# All solve-time histograms on one log-x axis, medians marked.
if [ ${#controllers[@]} -lt 2 ]; then
  echo "make-results: figures in $results/ (controllers: ${controllers[*]}; run logs in $RUNS_DIR/)" >&2
  exit 0
fi
others=()
for c in "${controllers[@]:1}"; do others+=("$RUNS_DIR/$c"); done
"$PYTHON" -B "$plot" "$RUNS_DIR/${controllers[0]}" --compare "${others[@]}" --compare-only --out "$results"
echo "make-results: figures in $results/ (controllers: ${controllers[*]}; run logs in $RUNS_DIR/)" >&2
