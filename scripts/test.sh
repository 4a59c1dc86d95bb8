#!/usr/bin/env bash
# Whole test suite: host build with AddressSanitizer + UndefinedBehaviorSanitizer, run by CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/stage-timer.sh
stage host-deps scripts/install-deps.sh host
extra=()
if [ -n "${CI:-}" ]; then extra+=(-DROCKET_REQUIRE_IPOPT=ON); fi  # CI must have the Ipopt reference
cmake --preset host-debug "${extra[@]}" >/dev/null
stage host-build cmake --build --preset host-debug
stage host-tests ctest --preset host-debug "$@"
