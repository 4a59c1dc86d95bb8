#!/usr/bin/env python3
"""Closed-loop landings from the stretch envelope of docs/cli.md (starts below 700 m), a by-hand companion of
the `stretch` campaign (docs/results.md, "The stretch envelope").

Per start height y0 (default 300, 400, 500 and 600 m): ten fixed starts (the corners of the x, alpha, vx,
vy, alpha_rate box that the envelope test flies, their two low-and-falling mirror images, the centre and
the reference start's x, alpha) and six uniform random points of the same box (Python's random.Random(5),
one stream over the heights in the order given). Each start is one `rocketsim simulate --scenario FILE
--json` of the built-in reference scenario with the start state and `touchdown.t_max = 35`.

Usage: scripts/stretch-envelope.py [--rocketsim PATH] [--formulation 'key = value; ...'] [Y0 ...]
  --formulation  extra lines for the scenario's [formulation.landing] table (e.g. 'sink_rate_min = 0.08')
Prints one line per start and a summary per height; exit status 0.
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import tomllib

# The fixed starts as corners of the landing envelope's x, alpha, vx, vy, alpha_rate box ("l" the low end,
# "h" the high end, "m" the middle), and the reference start's x, alpha.
CORNERS = ["lhhlh", "hllll", "lllhh", "hhhhl", "lhlll", "hhhhh", "mmmmm", "lllll", "hhhlh"]
REFERENCE_START = (100, 1.04, 0, 0, 0)
RANDOM_PER_HEIGHT = 6


def envelope_box(rocketsim):
    """The landing envelope's x, alpha, vx, vy, alpha_rate ranges, from its one definition (the built-in
    campaign `nominal` of rocketsim, host_sim/scenario/landing_envelope.hpp)."""
    p = subprocess.run([rocketsim, "montecarlo", "--campaign", "nominal", "--print-campaign"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("stretch-envelope: rocketsim failed (exit %d): %s" % (p.returncode, p.stderr.strip()[-400:]))
    initial = tomllib.loads(p.stdout)["initial"]
    keys = ("x", "alpha", "vx", "vy", "alpha_rate")
    return tuple(initial[k][0] for k in keys), tuple(initial[k][1] for k in keys)


def starts(heights, box):
    low, high = box
    ends = {"l": lambda i: low[i], "h": lambda i: high[i], "m": lambda i: 0.5 * (low[i] + high[i])}
    fixed_box = [tuple(ends[c](i) for i, c in enumerate(corner)) for corner in CORNERS] + [REFERENCE_START]
    rng = random.Random(5)
    for y0 in heights:
        fixed = [(s[0], y0) + s[1:] for s in fixed_box]
        rand = []
        for _ in range(RANDOM_PER_HEIGHT):
            x = rng.uniform(low[0], high[0])
            rest = tuple(rng.uniform(low[i], high[i]) for i in range(1, 5))
            rand.append((x, y0) + rest)
        yield y0, fixed + rand


def fly(rocketsim, state, formulation, workdir):
    path = os.path.join(workdir, "start.toml")
    with open(path, "w") as f:
        f.write('name = "stretch"\n[initial]\nstate = [%s]\n[touchdown]\nt_max = 35.0\n' %
                ", ".join("%.9g" % v for v in state))
        if formulation:
            f.write("[formulation.landing]\n%s\n" % "\n".join(p.strip() for p in formulation.split(";")))
    p = subprocess.run([rocketsim, "simulate", "--scenario", path, "--json"], capture_output=True, text=True)
    if not p.stdout.strip():
        sys.exit("stretch-envelope: rocketsim failed (exit %d): %s" % (p.returncode, p.stderr.strip()[-400:]))
    return json.loads(p.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rocketsim", default="build/host-release/host_sim/rocketsim")
    ap.add_argument("--formulation", default="")
    ap.add_argument("heights", nargs="*", type=float, default=[300, 400, 500, 600])
    a = ap.parse_args()
    summary = []
    with tempfile.TemporaryDirectory() as work:
        for y0, group in starts(a.heights, envelope_box(a.rocketsim)):
            landed = 0
            for s in group:
                d = fly(a.rocketsim, s, a.formulation, work)
                t = d.get("touchdown") or {}
                ok = d["outcome"] == "landed"
                landed += ok
                print("%-12s y0 %5.0f  start [%s]  t %6.2f  x_err %9.3f  vx %8.3f  vy %8.3f  failed %s" % (
                    d["outcome"], y0, ", ".join("%.2f" % v for v in s), t.get("t", float("nan")),
                    t.get("x", float("nan")) - 400.0, t.get("vx", float("nan")), t.get("vy", float("nan")),
                    ",".join(d.get("failed_checks") or []) or "-"), flush=True)
            summary.append((y0, landed, len(group)))
    for y0, landed, n in summary:
        print("y0 = %.0f m: %d of %d landed" % (y0, landed, n))


if __name__ == "__main__":
    main()
