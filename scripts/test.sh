#!/usr/bin/env bash
# Whole test suite: host build with AddressSanitizer + UndefinedBehaviorSanitizer, run by CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh host
cmake --preset host-debug >/dev/null
cmake --build --preset host-debug
ctest --preset host-debug "$@"
