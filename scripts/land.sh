#!/usr/bin/env bash
# Main job: build the host release preset and fly the built-in reference landing.
# Extra arguments go to `rocketsim simulate` (e.g. --json, --out results/landing).
# stdout carries only rocketsim's output (with --json: exactly one JSON object); the installer's and the
# build's messages go to stderr. ROCKET_LAND_PRESET picks another host preset (default host-release).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${ROCKET_LAND_PRESET:-host-release}
scripts/install-deps.sh host >&2
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target rocketsim >&2
exec "build/$preset/host_sim/rocketsim" simulate "$@"
