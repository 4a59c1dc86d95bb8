#!/usr/bin/env python3
"""Where the CI time goes, from the logs a build and a test run leave behind.

    scripts/ci-time-report.py [--build DIR] [--stages FILE] [--top N]

--build DIR   a build directory (default build/host-debug): its .ninja_log gives the wall time of every
              compile and link step of the last build, Testing/Temporary/CTestCostData.txt the time of
              every test of the last `ctest` run (grouped here by test binary / suite)
--stages FILE the stage log of a CI run (the lines "NAME SECONDS START" that scripts/stage-timer.sh writes
              to ROCKET_STAGE_LOG), or a saved CI output holding the "ci-stages:" line
--top N       rows of the per-step and per-test tables (default 25)

Prints Markdown tables on stdout (docs/ci-time.md is made from them). Ninja's times are wall times with
its default parallelism (cores + 2 jobs), so on a 2-core machine a step's CPU time is about half of it.
"""
import argparse
import collections
import os
import re
import sys


def ninja_steps(build):
    """{output: seconds} of the last build recorded in DIR/.ninja_log (v5: start end mtime output hash)."""
    path = os.path.join(build, ".ninja_log")
    steps = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            start, end, _mtime, output, _hash = line.rstrip("\n").split("\t")
            steps[output] = (int(end) - int(start)) / 1000.0  # later entries replace earlier builds
    return steps


def test_costs(build):
    """{test name: seconds} of the last ctest run (CTest's cost data: name runs average-seconds)."""
    path = os.path.join(build, "Testing", "Temporary", "CTestCostData.txt")
    costs = {}
    if not os.path.exists(path):
        return costs
    with open(path) as f:
        for line in f:
            if line.startswith("---"):
                break
            parts = line.split()
            if len(parts) >= 3:  # a value-parameterized test's name carries "  # GetParam() = ..."
                costs[parts[0]] = float(parts[-1])
    return costs


def read_stages(path):
    """[(stage, seconds)] from a stage log or from a CI output's "ci-stages:" line."""
    text = open(path).read()
    m = re.search(r"ci-stages: (.*); (?:total|wall)", text)
    if m:
        return [(name, int(secs)) for name, secs in re.findall(r"(\S+) (\d+) s", m.group(1))]
    return [(parts[0], int(parts[1])) for parts in (l.split() for l in text.splitlines()) if len(parts) >= 2]


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build/host-debug")
    ap.add_argument("--stages")
    ap.add_argument("--top", type=int, default=25)
    a = ap.parse_args()

    if a.stages:
        stages = read_stages(a.stages)
        total = sum(s for _, s in stages)
        print("### CI stages (seconds; stages that ran side by side overlap, so the shares are of their sum)\n")
        print(table(["stage", "s", "share"],
                    [(n, s, "%.0f %%" % (100.0 * s / total)) for n, s in stages] + [("sum", total, "")]))
        print()

    steps = ninja_steps(a.build)
    is_object = lambda k: k.endswith(".o") or k.endswith(".obj")
    compiles = {k: v for k, v in steps.items() if is_object(k)}
    links = {k: v for k, v in steps.items() if not is_object(k) and not k.endswith(".cmake")}
    print("### Build steps of `%s` (ninja wall seconds, %d jobs on %d cores)\n" % (
        a.build, (os.cpu_count() or 2) + 2, os.cpu_count() or 2))
    print("%d compile steps, %.0f s in all; %d link and other steps, %.0f s in all.\n" % (
        len(compiles), sum(compiles.values()), len(links), sum(links.values())))
    top = sorted(compiles.items(), key=lambda kv: -kv[1])[: a.top]
    print(table(["translation unit", "s"], [(re.sub(r"CMakeFiles/[^/]+\.dir/", "", k), "%.1f" % v)
                                            for k, v in top]))
    print()

    costs = test_costs(a.build)
    if costs:
        groups = collections.Counter()
        counts = collections.Counter()
        for name, secs in costs.items():
            suite = name.split(".")[0].split("/")[-1] if "." in name else name
            groups[suite] += secs
            counts[suite] += 1
        print("### Tests of `%s` (seconds per test, last ctest run)\n" % a.build)
        print("%d tests, %.0f s of test time in all.\n" % (len(costs), sum(costs.values())))
        print(table(["suite", "tests", "s"], [(g, counts[g], "%.1f" % s) for g, s in groups.most_common(a.top)]))
        print()
        print(table(["test", "s"], [(n, "%.1f" % s) for n, s in
                                    sorted(costs.items(), key=lambda kv: -kv[1])[: a.top]]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
