#!/usr/bin/env bash
# Whole test suite: host build with AddressSanitizer + UndefinedBehaviorSanitizer, run by CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh host
extra=()
if [ -n "${CI:-}" ]; then extra+=(-DROCKET_REQUIRE_IPOPT=ON); fi  # CI must have the Ipopt reference
cmake --preset host-debug "${extra[@]}" >/dev/null
cmake --build --preset host-debug
ctest --preset host-debug "$@"
