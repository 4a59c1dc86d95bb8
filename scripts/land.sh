#!/usr/bin/env bash
# Main job: build the host release preset and fly the built-in reference landing.
# Extra arguments go to `rocketsim simulate` (e.g. --json, --out results/landing).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh host
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target rocketsim
exec build/host-release/host_sim/rocketsim simulate "$@"
