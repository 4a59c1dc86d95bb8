#!/usr/bin/env bash
# scripts/land.sh --json prints exactly one JSON object on stdout (build and installer output go to stderr).
# Usage: land_json.sh PRESET   (the host preset whose build runs this test; it is configured and built
# again by land.sh, which finds it up to date)
set -euo pipefail
preset=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
ROCKET_LAND_PRESET=$preset "$root/scripts/land.sh" --json --quiet --t-max 2 > "$out"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
report = json.loads(text)  # fails on any byte outside the one object
assert isinstance(report, dict), "stdout is not a JSON object"
for key in ("outcome", "controller"):
    assert key in report, "missing key %r" % key
print("land.sh --json: one JSON object, %d bytes, outcome %s" % (len(text), report["outcome"]))
PY
