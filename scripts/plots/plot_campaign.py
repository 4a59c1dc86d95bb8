#!/usr/bin/python3
"""PNG figures of a `rocketsim montecarlo --out DIR` campaign (DIR/rows.csv, one row per run; docs/cli.md).

Usage: plot_campaign.py DIR [--out PNG_DIR]

Writes to PNG_DIR (default DIR) and lists the written files on stdout, one per line:
  touchdown_scatter.png      touchdown x error against touchdown vx, one colour per outcome (symlog axes
                             when a few far-off runs would squash the rest)
  touchdown_speed_hist.png   histograms of touchdown |vy| and |vx|, stacked by outcome
  touchdown_tilt_hist.png    histogram of touchdown |alpha|, stacked by outcome
  success_vs_parameters.png  fraction of runs landed against each dispersed parameter (a column with more
                             than one distinct value), ~10 equal-width bins, run count of each bin marked
The touchdown figures are skipped when no run touched down, the last one when no parameter is dispersed.
Columns are read by name; unknown columns are ignored.

Exit codes: 0 written; 1 rows.csv has no runs; 2 missing or malformed input (one line on stderr);
3 matplotlib is not installed.
Output is deterministic for a given input and matplotlib version (Agg, fixed sizes and dpi, no metadata).
"""

import argparse
import csv
import json
import math
import os
import sys

PROG = "plot_campaign.py"
DPI = 100
TOUCHDOWN = ["td_x_err", "td_vx", "td_vy", "td_alpha"]
REQUIRED = ["run", "outcome"] + TOUCHDOWN
PARAMETERS = ["x0", "y0", "alpha0", "vx0", "vy0", "alpha_rate0", "plant_mass", "plant_length", "thrust_scale",
              "thrust_bias", "nozzle_bias", "wind_x", "wind_y", "torque", "gust_x", "gust_y", "noise_scale",
              "delay_ticks", "wind_speed_x", "wind_speed_y", "turbulence_std", "sensor_delay_ticks", "thrust_lag",
              "nozzle_lag", "gust_speed_x", "gust_speed_y"]
OUTCOMES = ["landed", "hard_landing", "timeout", "diverged"]  # drawing order; any other outcome comes last
COLORS = {"landed": "tab:green", "hard_landing": "tab:red", "timeout": "tab:orange", "diverged": "tab:purple"}
BINS = 10  # success_vs_parameters: equal-width bins per parameter


class InputError(Exception):
    """A missing or malformed campaign directory or rows.csv (exit 2)."""


class NoRuns(Exception):
    """rows.csv has a header but no runs (exit 1)."""


def _number(text, where):
    """A CSV cell as float; empty cell -> nan (not applicable to this run)."""
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{where}: not a number: '{text}'") from None


def read_rows(path):
    """rows.csv as {column: list}: 'outcome' as str, the touchdown and present parameter columns as float."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = [r for r in csv.reader(f) if r]  # a blank line is not a run
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: cannot read: {e}") from None
    if not rows:
        raise InputError(f"{path}: empty file (expected a header line)")
    header = rows[0]
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise InputError(f"{path}:1: missing column(s) {', '.join(missing)} (not a rocketsim montecarlo rows.csv?)")
    if len(rows) < 2:
        raise NoRuns(f"{path}: no runs (header only)")
    index = {name: i for i, name in enumerate(header)}
    numeric = TOUCHDOWN + [c for c in PARAMETERS if c in index]
    cols = {c: [] for c in numeric + ["outcome"]}
    for line_no, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{line_no}: {len(row)} cells, the header has {len(header)}")
        cols["outcome"].append(row[index["outcome"]])
        for c in numeric:
            cols[c].append(_number(row[index[c]], f"{path}:{line_no}: column {c}"))
    return cols


# ----------------------------------------------------------------------------------------------------------
# Figures


def _save(fig, path):
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    import matplotlib.pyplot as plt

    plt.close(fig)


def _outcome_groups(np, outcome):
    """[(name, boolean mask)] for every outcome present, in drawing order."""
    names = [o for o in OUTCOMES if o in outcome] + sorted(set(outcome) - set(OUTCOMES))
    return [(o, outcome == o) for o in names]


def _symlog_if_spread(np, ax, axis, v):
    """Symlog scale on `axis` ('x' or 'y') when the largest |v| is far beyond the typical one."""
    a = np.abs(v[np.isfinite(v)])
    typical = float(np.median(a)) if a.size else 0.0
    if a.size and typical > 0 and a.max() > 50.0 * typical:
        (ax.set_xscale if axis == "x" else ax.set_yscale)("symlog", linthresh=typical)
        return " (symlog)"
    return ""


def plot_scatter(np, plt, cols, title, path):
    x, vx = np.asarray(cols["td_x_err"]), np.asarray(cols["td_vx"])
    td = np.isfinite(x) & np.isfinite(vx)
    fig, ax = plt.subplots(figsize=(9, 7))
    for name, mask in _outcome_groups(np, np.asarray(cols["outcome"])):
        m = mask & td
        if m.any():
            ax.scatter(vx[m], x[m], s=14, alpha=0.7, color=COLORS.get(name, "0.5"), label=f"{name} ({m.sum()})")
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.axvline(0.0, color="0.4", lw=0.8)
    ax.set_xlabel("touchdown vx [m/s]" + _symlog_if_spread(np, ax, "x", vx[td]))
    ax.set_ylabel("touchdown x error (x − pad) [m]" + _symlog_if_spread(np, ax, "y", x[td]))
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{title}\ntouchdown x error vs vx, {td.sum()} runs with a touchdown", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def _stacked_hist(np, ax, cols, column, label):
    """Histogram of |column| over the runs with a value, stacked by outcome; False when there is none."""
    v = np.abs(np.asarray(cols[column]))
    ok = np.isfinite(v)
    if not ok.any():
        ax.text(0.5, 0.5, f"no {column} values", ha="center", va="center", transform=ax.transAxes)
        return False
    groups = [(n, v[m & ok]) for n, m in _outcome_groups(np, np.asarray(cols["outcome"])) if (m & ok).any()]
    bins = np.histogram_bin_edges(v[ok], bins=40, range=(0.0, float(v[ok].max()) or 1.0))  # from 0: |value|
    ax.hist([g for _, g in groups], bins=bins, stacked=True, color=[COLORS.get(n, "0.5") for n, _ in groups],
            label=[f"{n} ({g.size})" for n, g in groups])
    ax.set_xlim(left=0.0)
    ax.set_xlabel(label)
    ax.set_ylabel("runs")
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="best", fontsize=8)
    return True


def plot_speed_hist(np, plt, cols, title, path):
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 5))
    _stacked_hist(np, ax0, cols, "td_vy", "touchdown |vy| [m/s]")
    _stacked_hist(np, ax1, cols, "td_vx", "touchdown |vx| [m/s]")
    fig.suptitle(f"{title}\ntouchdown speeds, runs with a touchdown", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def plot_tilt_hist(np, plt, cols, title, path):
    fig, ax = plt.subplots(figsize=(9, 5))
    _stacked_hist(np, ax, cols, "td_alpha", "touchdown |α| [rad]")
    ax.set_title(f"{title}\ntouchdown tilt, runs with a touchdown", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def dispersed(np, cols):
    """The parameter columns with more than one distinct finite value."""
    return [p for p in PARAMETERS if p in cols and np.unique(np.asarray(cols[p])[np.isfinite(cols[p])]).size > 1]


def plot_success(np, plt, cols, params, title, path):
    from matplotlib.ticker import MaxNLocator

    landed = np.asarray(cols["outcome"]) == "landed"
    ncols = min(4, len(params))
    nrows = math.ceil(len(params) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.6 * ncols, 3.0 * nrows), squeeze=False)
    for ax, p in zip(axes.ravel(), params):
        v = np.asarray(cols[p])
        ok = np.isfinite(v)
        values = np.unique(v[ok])
        if values.size <= BINS:  # few distinct values (e.g. delay_ticks): one bin per value
            centres, which = values, np.searchsorted(values, v[ok])
        else:
            edges = np.linspace(values[0], values[-1], BINS + 1)
            centres = 0.5 * (edges[:-1] + edges[1:])
            which = np.clip(np.digitize(v[ok], edges) - 1, 0, BINS - 1)  # the maximum goes into the last bin
        n = np.bincount(which, minlength=centres.size)
        k = np.bincount(which, weights=landed[ok], minlength=centres.size)
        has = n > 0
        rate = k[has] / n[has]
        ax.plot(centres[has], rate, color="tab:green", lw=0.8)
        ax.scatter(centres[has], rate, s=12 + 60 * n[has] / n.max(), color="tab:green", zorder=3)
        for c, r, cnt in zip(centres[has], rate, n[has]):
            ax.annotate(str(cnt), (c, r), xytext=(0, 4), textcoords="offset points", ha="center", fontsize=6)
        ax.set_ylim(-0.05, 1.12)
        ax.set_xlabel(p, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.xaxis.set_major_locator(MaxNLocator(5))  # long tick labels (e.g. nozzle_bias) would overlap
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.set_title(f"{int(ok.sum())} runs, {int(landed[ok].sum())} landed", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("fraction landed", fontsize=8)
    for ax in axes.ravel()[len(params):]:
        ax.set_visible(False)
    fig.suptitle(f"{title}\nsuccess rate against each dispersed parameter (binned; number: runs in the bin)",
                 fontsize=10)
    fig.tight_layout()
    _save(fig, path)


# ----------------------------------------------------------------------------------------------------------


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("dir", metavar="DIR", help="directory written by rocketsim montecarlo --out")
    p.add_argument("--out", metavar="PNG_DIR", help="output directory (created; default DIR)")
    return p.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    try:
        cols = read_rows(os.path.join(args.dir, "rows.csv"))
    except (InputError, NoRuns) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1 if isinstance(e, NoRuns) else 2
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

    out_dir = args.out or args.dir
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        print(f"{PROG}: error: {out_dir}: cannot create output directory: {e.strerror}", file=sys.stderr)
        return 2
    runs, landed = len(cols["outcome"]), cols["outcome"].count("landed")
    name = os.path.basename(os.path.normpath(args.dir))
    try:  # the campaign's name and seed from summary.json when it is there (not for a shard's directory)
        with open(os.path.join(args.dir, "summary.json")) as f:
            summary = json.load(f)
        name = f"'{summary['campaign']}' (seed {summary['seed']})"
    except (OSError, ValueError, KeyError):
        pass
    title = (f"Monte Carlo campaign {name}: {runs} run{'s' * (runs != 1)}, "
             f"{landed} landed ({100.0 * landed / runs:.1f} %)")
    has = lambda c: any(math.isfinite(v) for v in cols[c])  # noqa: E731
    figures = []
    if any(math.isfinite(a) and math.isfinite(b) for a, b in zip(cols["td_x_err"], cols["td_vx"])):
        figures.append(("touchdown_scatter.png", plot_scatter, ()))
    if has("td_vx") or has("td_vy"):
        figures.append(("touchdown_speed_hist.png", plot_speed_hist, ()))
    if has("td_alpha"):
        figures.append(("touchdown_tilt_hist.png", plot_tilt_hist, ()))
    params = dispersed(np, cols)
    if params:
        figures.append(("success_vs_parameters.png", plot_success, (params,)))
    written = []
    try:
        for base, plot, extra in figures:
            path = os.path.join(out_dir, base)
            plot(np, plt, cols, *extra, title, path)
            written.append(path)
    except OSError as e:
        print(f"{PROG}: error: cannot write {e.filename or out_dir}: {e.strerror}", file=sys.stderr)
        return 2
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
