#!/usr/bin/python3
"""PNG figures of `rocketsim bench --out DIR` runs (DIR/bench.csv, DIR/summary.json; docs/cli.md).

Usage: plot_bench.py RUN_DIR [--compare OTHER_RUN_DIR ...] [--labels A,B,...] [--out PNG_DIR] [--prefix STR]
                     [--quiet]

Writes to PNG_DIR (default RUN_DIR), each name prefixed with STR:
  bench_histogram.png  histograms (log x, log y) of the per-tick solve time (whole step: feedback + prepare),
                       of its feedback part and of the wake-up latency, with median / p99 / max marked, the
                       tick period drawn, and the run's conditions (scheduler, mlockall, pinning, load) in the
                       title
  bench_timeline.png   solve time and wake-up latency against the tick index (every tick, log y)
  bench_compare.png    with --compare: the solve-time histograms of RUN_DIR and every OTHER_RUN_DIR on one axis
                       (e.g. the idle and the loaded run)

Exit codes: 0 written; 2 missing or malformed input (one line on stderr); 3 matplotlib is not installed.
Output is deterministic for a given input and matplotlib version (Agg, fixed sizes and dpi, no metadata).
"""

import argparse
import csv
import json
import math
import os
import sys

PROG = "plot_bench.py"
DPI = 100
REQUIRED = ["tick", "wake_latency_us", "feedback_us", "prepare_us", "solve_us", "miss"]


class InputError(Exception):
    """A missing or malformed run directory, CSV or JSON file (exit 2)."""


def read_ticks(path):
    """Numeric columns of bench.csv as {name: list of float}."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: cannot read: {e}") from None
    if not rows or not rows[0]:
        raise InputError(f"{path}: empty file (expected a header line)")
    header = rows[0]
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise InputError(f"{path}:1: missing column(s) {', '.join(missing)} (not a rocketsim bench.csv?)")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    index = {name: i for i, name in enumerate(header)}
    cols = {c: [] for c in REQUIRED}
    for line_no, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{line_no}: {len(row)} fields, header has {len(header)}")
        for c in REQUIRED:
            try:
                cols[c].append(float(row[index[c]]))
            except ValueError:
                raise InputError(f"{path}:{line_no}: column {c}: not a number: '{row[index[c]]}'") from None
    return cols


def read_summary(path):
    if not os.path.isfile(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: cannot read JSON: {e}") from None


class Run:
    def __init__(self, run_dir, label=None):
        self.dir = run_dir
        self.ticks = read_ticks(os.path.join(run_dir, "bench.csv"))
        self.summary = read_summary(os.path.join(run_dir, "summary.json"))
        self.label = label or os.path.basename(os.path.normpath(run_dir))

    def conditions(self):
        c = self.summary.get("conditions", {})
        if not c:
            return ""
        la = c.get("loadavg_start", [math.nan] * 3)
        pin = f"cpu {c.get('cpu_requested')}" if c.get("pinned") else "not pinned"
        return (f"{c.get('scheduler', '?')} prio {c.get('priority', '?')}, "
                f"mlockall {'ok' if c.get('mlockall') else 'no'}, {pin}, "
                f"{c.get('load_processes', 0)} load processes, loadavg {la[0]:.2f}, nproc {c.get('nproc', '?')}")

    def title(self):
        s = self.summary
        head = f"{self.label}: {len(self.ticks['tick'])} ticks"
        if s:
            head += f" at {s.get('rate_hz', math.nan):g} Hz, {s.get('deadline_misses', '?')} deadline misses"
        cond = self.conditions()
        return head + ("\n" + cond if cond else "")


def _save(fig, path):
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    import matplotlib.pyplot as plt

    plt.close(fig)


def _stats(np, d):
    d = np.sort(d)
    return float(np.median(d)), float(np.quantile(d, 0.99)), float(d[-1])


def _log_bins(np, arrays, n=70):
    pos = [a[a > 0] for a in arrays if a.size]
    pos = [a for a in pos if a.size]
    if not pos:
        return np.logspace(0, 1, n)
    lo = min(a.min() for a in pos)
    hi = max(a.max() for a in pos)
    if hi <= lo:
        hi = lo * 1.01 + 1e-9
    return np.logspace(math.log10(lo), math.log10(hi), n)


def plot_histogram(np, plt, run, path):
    t = run.ticks
    series = [("solve (step: feedback + prepare)", np.array(t["solve_us"]), "tab:blue"),
              ("feedback (measurement -> command)", np.array(t["feedback_us"]), "tab:green"),
              ("wake-up latency", np.array(t["wake_latency_us"]), "tab:red")]
    fig, ax = plt.subplots(figsize=(10, 6.5))
    bins = _log_bins(np, [s[1] for s in series])
    for i, (name, d, c) in enumerate(series):
        dpos = d[d > 0]
        if not dpos.size:
            continue
        med, p99, mx = _stats(np, d)
        ax.hist(dpos, bins=bins, histtype="step", lw=1.5, color=c,
                label=f"{name}: median {med:.0f} µs, p99 {p99:.0f} µs, max {mx:.0f} µs")
        ax.axvline(med, color=c, ls="--", lw=1.0)
        ax.axvline(mx, color=c, ls=":", lw=1.0)
    period = run.summary.get("period_us")
    if period:
        ax.axvline(period, color="black", lw=1.5)
        ax.annotate(f"period {period:.0f} µs", xy=(period, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(-4, -12), textcoords="offset points", ha="right", fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("per tick [µs] (log scale); dashed: median, dotted: max")
    ax.set_ylabel("ticks (log scale)")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=8, ncol=1, frameon=False)
    ax.set_title(run.title(), fontsize=9)
    fig.tight_layout()
    _save(fig, path)


def plot_timeline(np, plt, run, path):
    t = run.ticks
    k = np.array(t["tick"])
    fig, ax = plt.subplots(figsize=(12, 4.5))
    ax.plot(k, np.maximum(np.array(t["solve_us"]), 1e-3), ".", ms=1.5, color="tab:blue", label="solve (step)")
    ax.plot(k, np.maximum(np.array(t["wake_latency_us"]), 1e-3), ".", ms=1.5, color="tab:red",
            label="wake-up latency")
    miss = np.array(t["miss"]) > 0
    if miss.any():
        ax.plot(k[miss], np.array(t["solve_us"])[miss], "x", ms=3, color="black", label="deadline miss")
    period = run.summary.get("period_us")
    if period:
        ax.axhline(period, color="black", lw=1.0, label=f"period {period:.0f} µs")
    ax.set_yscale("log")
    ax.set_xlabel("tick")
    ax.set_ylabel("[µs] (log scale)")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(loc="upper right", fontsize=8, markerscale=3)
    ax.set_title(run.title(), fontsize=9)
    fig.tight_layout()
    _save(fig, path)


def plot_compare(np, plt, runs, path):
    data = [np.array(r.ticks["solve_us"]) for r in runs]
    fig, ax = plt.subplots(figsize=(10, 6.5))
    bins = _log_bins(np, data)
    colors = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown"]
    for i, (r, d) in enumerate(zip(runs, data)):
        med, p99, mx = _stats(np, d)
        c = colors[i % len(colors)]
        ax.hist(d[d > 0], bins=bins, histtype="step", lw=1.5, color=c,
                label=f"{r.label}: {d.size} ticks, median {med:.0f} µs, p99 {p99:.0f} µs, max {mx:.0f} µs, "
                      f"{r.summary.get('deadline_misses', '?')} misses")
        ax.axvline(med, color=c, ls="--", lw=1.0)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("controller step() per tick [µs] (log scale); dashed: median")
    ax.set_ylabel("ticks (log scale)")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=8, ncol=1, frameon=False)
    ax.set_title("per-tick solve time: " + " vs ".join(r.label for r in runs), fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory written by rocketsim bench --out")
    p.add_argument("--compare", metavar="OTHER_RUN_DIR", nargs="+", default=[], action="extend",
                   help="more run directories: adds bench_compare.png")
    p.add_argument("--labels", help="comma-separated labels of RUN_DIR and the --compare runs")
    p.add_argument("--out", metavar="PNG_DIR", help="output directory (created; default RUN_DIR)")
    p.add_argument("--prefix", default="", help="prefix of the PNG file names")
    p.add_argument("--quiet", action="store_true", help="do not list the written files on stdout")
    return p.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    dirs = [args.run_dir] + args.compare
    labels = args.labels.split(",") if args.labels else [None] * len(dirs)
    if len(labels) != len(dirs):
        print(f"{PROG}: error: --labels: {len(labels)} labels for {len(dirs)} runs", file=sys.stderr)
        return 2
    try:
        runs = [Run(d, lab) for d, lab in zip(dirs, labels)]
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        matplotlib.rcdefaults()  # ignore any user matplotlibrc
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        print(f"{PROG}: error: matplotlib is not available for {sys.executable} ({e}); "
              "install python3-matplotlib (scripts/install-deps.sh)", file=sys.stderr)
        return 3
    out_dir = args.out or args.run_dir
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        print(f"{PROG}: error: {out_dir}: cannot create output directory: {e.strerror}", file=sys.stderr)
        return 2
    name = lambda base: os.path.join(out_dir, args.prefix + base)  # noqa: E731
    written = []
    try:
        plot_histogram(np, plt, runs[0], name("bench_histogram.png"))
        written.append(name("bench_histogram.png"))
        plot_timeline(np, plt, runs[0], name("bench_timeline.png"))
        written.append(name("bench_timeline.png"))
        if len(runs) > 1:
            plot_compare(np, plt, runs, name("bench_compare.png"))
            written.append(name("bench_compare.png"))
    except OSError as e:
        print(f"{PROG}: error: cannot write {e.filename or out_dir}: {e.strerror}", file=sys.stderr)
        return 2
    if not args.quiet:
        for w in written:
            print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
