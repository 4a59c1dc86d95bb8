#!/usr/bin/env bash
# Flight targets: cross builds (presets cortex-m7, cortex-m4f, aarch64-linux), the target-side tests under
# QEMU through CTest, then the processor-in-the-loop landing (`rocketsim pil`) checked against its
# acceptance limits. Run after scripts/test.sh (PIL uses its host build). docs/targets.md.
# The three cross builds run side by side, then the three emulated test suites and PIL (single-threaded,
# and their figures are instruction counts under QEMU -icount, not times); each job's output is printed
# whole when its group has finished (docs/ci-time.md).
# Usage: scripts/test-targets.sh [PRESET...]     (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/stage-timer.sh
stage cross-deps scripts/install-deps.sh cross
presets=("$@")
[ ${#presets[@]} -eq 0 ] && presets=(cortex-m7 cortex-m4f aarch64-linux)

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

# side_by_side NAME CMD... [--- NAME CMD...]...: runs the jobs in the background, each as a stage with its
# output in a log, waits for all, prints the logs in order and fails if any job failed.
side_by_side() {
  local names=() pids=() failed=() i
  while [ $# -gt 0 ]; do
    local name=$1 cmd=()
    shift
    while [ $# -gt 0 ] && [ "$1" != "---" ]; do cmd+=("$1"); shift; done
    [ $# -gt 0 ] && shift
    ( stage "$name" "${cmd[@]}" ) > "$logs/$name.log" 2>&1 &
    names+=("$name"); pids+=($!)
  done
  for i in "${!pids[@]}"; do wait "${pids[$i]}" || failed+=("${names[$i]}"); done
  for name in "${names[@]}"; do
    echo "==== $name"
    cat "$logs/$name.log"
  done
  if [ ${#failed[@]} -ne 0 ]; then
    echo "test-targets: failed: ${failed[*]}" >&2
    return 1
  fi
}

# The three cross builds side by side (each has a handful of heavy translation units; one after the other
# they leave a core idle at the end of each).
jobs=()
for p in "${presets[@]}"; do
  cmake --preset "$p" >/dev/null
  jobs+=("build-$p" cmake --build --preset "$p" -j "$(nproc)" ---)
done
side_by_side "${jobs[@]}"

# PIL: the reference landing with the controller on the emulated Cortex-M7.
run_pil() {
  rocketsim=""
  for b in build/host-debug build/host-release; do
    if [ -x "$b/host_sim/rocketsim" ]; then rocketsim="$b/host_sim/rocketsim"; break; fi
  done
  if [[ " ${presets[*]} " == *" cortex-m7 "* ]] && [ -n "$rocketsim" ]; then
    out=build/cortex-m7/pil.json
    "$rocketsim" pil --json > "$out" || return 1
    # Acceptance (docs/targets.md, docs/tick-contract.md): landed like the native twin; a clean link; every
    # tick within ROCKET_PIL_TICK_MAX instructions (default 4e6, the tick contract: 62.5 % of the 20 ms period
    # at 480 MHz and CPI 1.5; the cold start is the pre-flight solve, before the first tick), the median
    # within ROCKET_PIL_INSTRUCTION_BUDGET (default 2.5e6), every feedback (measurement to command) within
    # ROCKET_PIL_FEEDBACK_MAX (default 2e4); the closed-loop trajectories agree within ROCKET_PIL_STATE_DIFF
    # [m or rad] (default 0: the twin executable has the target's arithmetic and the firmware's own sin/cos,
    # so the two are bit-identical, and so are the commands of the same-input shadow; docs/targets.md,
    # "Agreement").
    /usr/bin/python3 - "$out" "${ROCKET_PIL_INSTRUCTION_BUDGET:-2.5e6}" "${ROCKET_PIL_STATE_DIFF:-0}" \
      "${ROCKET_PIL_TICK_MAX:-4e6}" "${ROCKET_PIL_FEEDBACK_MAX:-2e4}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
budget, tick_max, feedback_max = float(sys.argv[2]), float(sys.argv[4]), float(sys.argv[5])
diff_limit = float(sys.argv[3])
shadow = r["same_input_command_diff"]
checks = {
    "landed": r["outcome"] == "landed",
    "native twin landed with the same tick count": r["native"]["outcome"] == "landed"
                                                    and r["native"]["ticks"] == r["ticks"],
    "instructions_per_tick.median <= %g" % budget: r["instructions_per_tick"]["median"] <= budget,
    "instructions_per_tick.max <= %g" % tick_max: r["instructions_per_tick"]["max"] <= tick_max,
    "pre-flight solve usable": r["preflight"]["usable"],
    "instructions_per_feedback.max <= %g" % feedback_max: r["instructions_per_feedback"]["max"] <= feedback_max,
    "native twin is the twin executable": r["native"].get("twin") == "process",
    "max_state_diff_vs_native <= %g" % diff_limit: r["max_state_diff_vs_native"] <= diff_limit,
    "same-input commands within %g (thrust, nozzle), same statuses" % diff_limit:
        shadow["thrust_N"] <= diff_limit and shadow["nozzle_rad"] <= diff_limit and shadow["status_mismatches"] == 0,
    "no link errors": all(v == 0 for k, v in r["link_errors"]["target"].items() if k != "frames_ok")
                      and all(v == 0 for v in r["link_errors"]["host"].values()),
}
for name, ok in checks.items():
    print(("ok   " if ok else "FAIL ") + name)
print("pil: instructions per tick median %d max %d, per feedback median %d max %d; pre-flight solve %d (%s); "
      "max state diff vs native (%s twin) %.3g" % (
    r["instructions_per_tick"]["median"], r["instructions_per_tick"]["max"],
    r["instructions_per_feedback"]["median"], r["instructions_per_feedback"]["max"], r["preflight"]["instructions"],
    r["preflight"]["sqp_status"], r["native"].get("twin", "?"), r["max_state_diff_vs_native"]))
failed = sum(not ok for ok in checks.values())
print("pil: %d passed, %d failed" % (len(checks) - failed, failed))
sys.exit(1 if failed else 0)
PY
  else
    echo "test-targets: PIL skipped (needs the cortex-m7 preset and a host build of rocketsim)"
  fi
}
jobs=()
for p in "${presets[@]}"; do jobs+=("tests-$p" ctest --preset "$p" ---); done
side_by_side "${jobs[@]}" pil run_pil
