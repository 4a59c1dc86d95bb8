#!/usr/bin/python3
"""PNG figures of `rocketsim simulate --out DIR` runs (DIR/log.csv, DIR/summary.json; docs/cli.md).

Usage: plot_run.py RUN_DIR [--compare OTHER_RUN_DIR ...] [--out PNG_DIR] [--prefix STR] [--compare-only] [--quiet]

Writes to PNG_DIR (default RUN_DIR), each name prefixed with STR:
  panels.png       alpha, alpha rate, vy, x, nozzle angle and thrust over time (the seed paper's Figures 6-7):
                   the true state (solid) and the controller's one-tick-ahead prediction (dotted, drawn at the
                   tick it predicts); the applied command (solid) and the raw controller output (dotted)
  panels_first35s.png, panels_last35s.png
                   the same for the first and the last 35 s (the windows of Figures 6 and 7), only when the
                   run is longer than 35 s
  trajectory.png   x-y path of the centre of mass with the body drawn as a rotated rectangle at regular
                   intervals (enlarged on the whole path, true size on the final approach), pad marked
  solve_time.png   histogram of the per-tick controller step time (log x), median marked
  solve_time_compare.png
                   with --compare: the histograms of RUN_DIR and every OTHER_RUN_DIR on one log-x axis

Exit codes: 0 written; 2 missing or malformed input (one line on stderr); 3 matplotlib is not installed.
Output is deterministic for a given input and matplotlib version (Agg, fixed sizes and dpi, no metadata).
"""

import argparse
import csv
import json
import math
import os
import sys

PROG = "plot_run.py"
DPI = 100
FIRST_LAST_WINDOW = 35.0  # [s] the windows of the seed paper's Figures 6 and 7

STATE = ["x", "y", "alpha", "vx", "vy", "alpha_rate"]
PRED = ["pred_" + s for s in STATE]
REQUIRED = ["t"] + STATE + ["thrust", "nozzle"] + PRED + ["solve_us"]
OPTIONAL_NUMERIC = ["thrust_cmd", "nozzle_cmd", "iterations", "solver_us"]


class InputError(Exception):
    """A missing or malformed run directory, CSV or JSON file (exit 2)."""


# ----------------------------------------------------------------------------------------------------------
# Reading a run directory


def _number(text, where):
    """A CSV cell as float; empty cell -> nan (the value was not reported)."""
    if text == "":
        return math.nan
    try:
        return float(text)  # accepts nan / inf, written for non-finite raw commands
    except ValueError:
        raise InputError(f"{where}: not a number: '{text}'") from None


def read_log(path):
    """Columns of log.csv as {name: list of float} (numeric columns only) plus 'status' (list of str)."""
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
        raise InputError(f"{path}:1: missing column(s) {', '.join(missing)} (not a rocketsim log.csv?)")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    index = {name: i for i, name in enumerate(header)}
    numeric = REQUIRED + [c for c in OPTIONAL_NUMERIC if c in index]
    cols = {c: [] for c in numeric}
    cols["status"] = []
    for line_no, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{line_no}: {len(row)} cells, the header has {len(header)}")
        for c in numeric:
            cols[c].append(_number(row[index[c]], f"{path}:{line_no}: column {c}"))
        cols["status"].append(row[index["status"]] if "status" in index else "")
    t = cols["t"]
    if any(not math.isfinite(v) for v in t) or any(b <= a for a, b in zip(t, t[1:])):
        raise InputError(f"{path}: column t must be finite and increasing")
    return cols


def read_summary(path):
    """summary.json as a dict, or {} when the file does not exist."""
    if not os.path.exists(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: malformed JSON: {e}") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a JSON object")
    return data


def _get(d, *keys, default=None):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


class Run:
    """One run directory: the log columns and the summary's values the figures use."""

    def __init__(self, run_dir):
        if not os.path.isdir(run_dir):
            raise InputError(f"{run_dir}: no such run directory")
        self.dir = run_dir
        self.log = read_log(os.path.join(run_dir, "log.csv"))
        self.summary = read_summary(os.path.join(run_dir, "summary.json"))
        s = self.summary
        cfg = s.get("scenario_config", {})
        t = self.log["t"]
        rate = _get(s, "rate_hz") or _get(cfg, "simulation", "rate_hz")
        self.dt = 1.0 / float(rate) if rate else (t[1] - t[0] if len(t) > 1 else 0.02)  # [s] tick
        # Body geometry of the simulated truth (plant), else the controller's vehicle, else the reference.
        self.length = float(_get(cfg, "plant", "length", default=_get(cfg, "vehicle", "length", default=10.0)))
        self.width = float(_get(cfg, "plant", "width", default=_get(cfg, "vehicle", "width", default=1.0)))
        self.target_x = float(_get(s, "target_x", default=_get(cfg, "target", "x", default=400.0)))
        self.thrust_max = _get(cfg, "plant", "thrust_max", default=_get(cfg, "vehicle", "thrust_max"))
        self.thrust_min = _get(cfg, "plant", "thrust_min", default=_get(cfg, "vehicle", "thrust_min"))
        self.nozzle_max = _get(cfg, "plant", "nozzle_max", default=_get(cfg, "vehicle", "nozzle_max"))
        self.controller = s.get("controller") or os.path.basename(os.path.normpath(run_dir))
        self.outcome = s.get("outcome")
        self.final_state = s.get("final_state")  # touchdown / end state (not a log row)
        self.t_end = float(s.get("t_end", t[-1]))

    def title(self):
        parts = [f"controller {self.controller}"]
        scen = self.summary.get("scenario")
        if scen:
            parts.append(f"scenario {scen}")
        if self.outcome:
            text = f"outcome {self.outcome}"
            td = self.summary.get("touchdown")
            if isinstance(td, dict) and "t" in td:
                text += (f" at t = {td['t']:.2f} s (x_err {td.get('x_err', math.nan):+.2f} m, "
                         f"vx {td.get('vx', math.nan):+.2f} m/s, vy {td.get('vy', math.nan):+.2f} m/s)")
            parts.append(text)
        return ", ".join(parts)


def unique_labels(runs):
    """Controller names, with the directory name added where two runs share one."""
    names = [r.controller for r in runs]
    out = []
    for r, n in zip(runs, names):
        out.append(n if names.count(n) == 1 else f"{n} ({os.path.basename(os.path.normpath(r.dir))})")
    return out


# ----------------------------------------------------------------------------------------------------------
# Figures


def _save(fig, path):
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    import matplotlib.pyplot as plt

    plt.close(fig)


def plot_panels(np, plt, run, path, t_lo=None, t_hi=None, window_name=""):
    """Figures 6-7: alpha, alpha rate, vy, x, nozzle angle, thrust against time."""
    log = run.log
    t = np.asarray(log["t"])
    t_pred = t + run.dt  # pred_* of row k is the state predicted for the next tick
    deg = 180.0 / math.pi
    panels = [
        ("alpha", "α [deg]", deg),
        ("alpha_rate", "α̇ [deg/s]", deg),
        ("vy", "ẏ [m/s]", 1.0),
        ("x", "x [m]", 1.0),
    ]
    fig, axes = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    axes = axes.ravel()
    for ax, (col, label, scale) in zip(axes, panels):
        ax.plot(t, np.asarray(log[col]) * scale, color="tab:blue", lw=1.4, label="measured (true state)")
        pred = np.asarray(log["pred_" + col]) * scale
        if np.isfinite(pred).any():
            err = np.abs(pred[:-1] - np.asarray(log[col][1:]) * scale)  # prediction of row k vs row k + 1
            err = err[np.isfinite(err)]
            note = f", max |error| {err.max():.2g}" if err.size else ""
            ax.plot(t_pred, pred, color="tab:red", lw=1.2, ls=":", label=f"predicted (one tick ahead{note})")
        ax.set_ylabel(label)
    axes[3].axhline(run.target_x, color="0.4", lw=0.8, ls="--", label=f"pad x = {run.target_x:g} m")

    ax = axes[4]
    ax.plot(t, np.asarray(log["nozzle"]) * deg, color="tab:blue", lw=1.2, label="applied")
    if "nozzle_cmd" in log:
        ax.plot(t, np.asarray(log["nozzle_cmd"]) * deg, color="tab:red", lw=1.0, ls=":", label="controller output")
    if run.nozzle_max is not None:
        for sgn in (1, -1):
            ax.axhline(sgn * float(run.nozzle_max) * deg, color="0.4", lw=0.8, ls="--")
    ax.set_ylabel("nozzle angle θ [deg]")

    ax = axes[5]
    ax.plot(t, log["thrust"], color="tab:blue", lw=1.2, label="applied")
    if "thrust_cmd" in log:
        ax.plot(t, log["thrust_cmd"], color="tab:red", lw=1.0, ls=":", label="controller output")
    for lim in (run.thrust_min, run.thrust_max):
        if lim is not None:
            ax.axhline(float(lim), color="0.4", lw=0.8, ls="--")
    ax.set_ylabel("thrust F [N]")

    lo = t[0] if t_lo is None else t_lo
    hi = max(t[-1] + run.dt, run.t_end) if t_hi is None else t_hi
    for i, ax in enumerate(axes):
        ax.set_xlim(lo, hi)
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.legend(loc="best", fontsize=8)
        if i >= 4:
            ax.set_xlabel("t [s]")
    fig.suptitle(run.title() + (f"\n{window_name}" if window_name else ""), fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def _body_corners(np, base, alpha, length, width):
    """Corners (4 x 2) of the body standing on `base` (nozzle end), tilted by alpha clockwise from vertical."""
    up = np.array([math.sin(alpha), math.cos(alpha)])  # body axis, nozzle -> nose
    right = np.array([math.cos(alpha), -math.sin(alpha)])
    hw = 0.5 * width
    return np.array([base - hw * right, base + hw * right, base + length * up + hw * right, base + length * up - hw * right])


def _draw_body(np, ax, run, state, scale, command=None, plume_per_newton=0.0, fc="0.85"):
    """The body at `state` ([x, y, alpha, ...]) drawn `scale` times its size from its true nozzle point, with an
    exhaust line along -thrust of length plume_per_newton * F when `command` = (F, theta) is given."""
    from matplotlib.patches import Polygon

    x, y, a = state[0], state[1], state[2]
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(a)):
        return
    up = np.array([math.sin(a), math.cos(a)])
    base = np.array([x, y + 0.5 * run.length]) - 0.5 * run.length * up  # nozzle end, world frame
    ax.add_patch(Polygon(_body_corners(np, base, a, run.length * scale, run.width * scale), closed=True, fc=fc,
                         ec="k", lw=0.8, zorder=3))
    if command is not None:
        f, th = command
        if math.isfinite(f) and math.isfinite(th) and f > 0:
            d = -np.array([math.sin(a + th), math.cos(a + th)]) * f * plume_per_newton
            ax.plot([base[0], base[0] + d[0]], [base[1], base[1] + d[1]], color="tab:orange", lw=1.5, zorder=2)


def _row_state(log, k):
    return [log[c][k] for c in STATE]


def plot_trajectory(np, plt, run, path):
    log = run.log
    n = len(log["t"])
    x = np.asarray(log["x"])
    h = np.asarray(log["y"]) + 0.5 * run.length  # [m] centre-of-mass height above the pad
    final = run.final_state if run.final_state and len(run.final_state) >= 3 else None
    if final is not None:
        x = np.append(x, final[0])
        h = np.append(h, final[1] + 0.5 * run.length)
    finite = np.isfinite(x) & np.isfinite(h)
    if not finite.any():
        raise InputError(f"{run.dir}/log.csv: no finite positions")
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 7), gridspec_kw={"width_ratios": [3, 2]})
    span = max(float(np.ptp(x[finite])), float(np.ptp(h[finite])), 1.0)
    thrust_ref = float(run.thrust_max) if run.thrust_max else max(1.0, float(np.nanmax(log["thrust"])))
    end_fc = "tab:green" if run.outcome == "landed" else ("tab:red" if run.outcome else "0.6")
    end_label = f"end state ({run.outcome})" if run.outcome else "end state"

    # Whole path: a body every 1/16 of the run (skipped where it would overlap the previous one), enlarged.
    scale = max(1.0, float(round(0.06 * span / run.length)))
    step = max(1, n // 16)
    ax0.plot(x[finite], h[finite], color="tab:blue", lw=1.2, label="centre of mass")
    last = None
    for k in range(0, n, step):
        p = np.array([x[k], h[k]])
        if not np.isfinite(p).all() or (last is not None and np.hypot(*(p - last)) < 1.2 * run.length * scale):
            continue
        _draw_body(np, ax0, run, _row_state(log, k), scale, (log["thrust"][k], log["nozzle"][k]),
                   0.8 * run.length * scale / thrust_ref)
        last = p
    end_state = final if final is not None else _row_state(log, n - 1)
    _draw_body(np, ax0, run, end_state, scale, fc=end_fc)
    ax0.set_title(f"whole descent (body drawn ×{scale:g} from its nozzle point, every {step * run.dt:.2f} s "
                  "where they do not overlap)", fontsize=9)

    # Final approach at true size: a body each time the height falls by 1.25 body lengths, and the end state.
    h_end = float(h[finite][-1])
    window = 5.5 * run.length
    near = finite & (h <= h_end + window)
    first_near = int(np.argmax(near))
    near[first_near:] = finite[first_near:]  # one contiguous tail of the path
    ax1.plot(x[near], h[near], color="tab:blue", lw=1.2)
    for j in range(4, 0, -1):
        level = h_end + 1.25 * run.length * j
        hits = [k for k in range(first_near, n) if finite[k] and h[k] <= level]
        if hits:
            k = hits[0]
            _draw_body(np, ax1, run, _row_state(log, k), 1.0, (log["thrust"][k], log["nozzle"][k]),
                       1.0 * run.length / thrust_ref)
    _draw_body(np, ax1, run, end_state, 1.0, fc=end_fc)
    ax1.set_title("final approach, true size" if h_end < window else "end of the run, true size", fontsize=9)
    cx = 0.5 * (float(x[near].min()) + float(x[near].max()))
    half = 0.5 * max(float(np.ptp(x[near])), window) + run.length
    ax1.set_xlim(cx - half, cx + half)
    floor = 0.0 if h_end < window else h_end - 0.5 * window  # ground in view unless the run ended high up
    ax1.set_ylim(floor - 0.15 * half, floor + 1.85 * half)
    if not (cx - half <= run.target_x <= cx + half):
        right = run.target_x > cx
        ax1.annotate(f"pad at x = {run.target_x:g} m " + ("→" if right else "←"), xy=(0.98 if right else 0.02, 0.04),
                     xycoords="axes fraction", ha="right" if right else "left", color="tab:green", fontsize=9)

    # Whole-path view: the path, the pad and the enlarged bodies, with margins.
    x_lo = min(float(x[finite].min()), run.target_x) - 0.08 * span
    x_hi = max(float(x[finite].max()), run.target_x) + 0.08 * span
    ax0.set_xlim(x_lo, x_hi)
    ax0.set_ylim(-0.08 * span, float(h[finite].max()) + run.length * scale + 0.05 * span)
    for ax in (ax0, ax1):
        from matplotlib.patches import Rectangle

        ground = 1e3 * (span + abs(x_lo) + abs(x_hi))  # [m] beyond any view; the limits are set explicitly
        ax.add_patch(Rectangle((-ground, -ground), 2.0 * ground, ground, fc="tan", alpha=0.6, lw=0, zorder=2.5))
        ax.axhline(0.0, color="saddlebrown", lw=1.0, zorder=2.6)
        ax.plot([run.target_x - 5.0, run.target_x + 5.0], [0.0, 0.0], color="tab:green", lw=5, solid_capstyle="butt",
                label=f"pad (x = {run.target_x:g} m)", zorder=4)
        ax.plot([run.target_x], [0.0], marker="v", color="tab:green", ms=9, zorder=4)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("centre-of-mass height above the pad, y + L/2 [m]")
        ax.grid(True, lw=0.4, alpha=0.6)
    ax0.plot([], [], color="tab:orange", lw=1.5, label="exhaust (length ∝ thrust)")
    ax0.fill([], [], fc=end_fc, ec="k", label=end_label)
    ax0.legend(loc="best", fontsize=8)
    fig.suptitle(run.title(), fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def _solve_times(np, run):
    v = np.asarray(run.log["solve_us"])
    return v[np.isfinite(v) & (v > 0)]


def plot_solve_times(np, plt, runs, labels, path, title):
    """Histograms of the timed step() per tick on a log-x axis, shared bins, medians marked."""
    data = [_solve_times(np, r) for r in runs]
    nonempty = [d for d in data if d.size]
    fig, ax = plt.subplots(figsize=(10, 5.5))
    if nonempty:
        lo = min(d.min() for d in nonempty)
        hi = max(d.max() for d in nonempty)
        if hi <= lo:
            hi = lo * 1.01 + 1e-9
        bins = np.logspace(math.log10(lo), math.log10(hi), 60)
        colors = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown"]
        for i, (d, lab) in enumerate(zip(data, labels)):
            c = colors[i % len(colors)]
            if not d.size:
                continue
            med = float(np.median(d))
            p99 = float(np.sort(d)[max(0, math.ceil(0.99 * d.size) - 1)])
            ax.hist(d, bins=bins, histtype="stepfilled" if len(runs) == 1 else "step", lw=1.5, color=c,
                    alpha=0.8 if len(runs) == 1 else 1.0,
                    label=f"{lab}: {d.size} ticks, median {med:.0f} µs, p99 {p99:.0f} µs, max {d.max():.0f} µs")
            ax.axvline(med, color=c, ls="--", lw=1.2)
            ax.annotate(f"median {med:.0f} µs", xy=(med, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(3, -12 - 12 * i), textcoords="offset points", color=c, fontsize=8)
        ax.set_xscale("log")
        ax.legend(loc="upper right", fontsize=8)
    else:
        ax.text(0.5, 0.5, "no solve times in the log", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("controller step() wall time per tick [µs] (log scale)")
    ax.set_ylabel("ticks")
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path)


# ----------------------------------------------------------------------------------------------------------


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("run_dir", metavar="RUN_DIR", help="directory written by rocketsim simulate --out")
    p.add_argument("--compare", metavar="OTHER_RUN_DIR", nargs="+", default=[], action="extend",
                   help="more run directories: adds solve_time_compare.png")
    p.add_argument("--out", metavar="PNG_DIR", help="output directory (created; default RUN_DIR)")
    p.add_argument("--prefix", default="", help="prefix of the PNG file names")
    p.add_argument("--compare-only", action="store_true", help="write only solve_time_compare.png (needs --compare)")
    p.add_argument("--quiet", action="store_true", help="do not list the written files on stdout")
    return p.parse_args(argv)


def write_run_figures(np, plt, run, name):
    """The figures of one run; returns the paths written."""
    written = []
    plot_panels(np, plt, run, name("panels.png"))
    written.append(name("panels.png"))
    t = run.log["t"]
    if run.t_end - t[0] > FIRST_LAST_WINDOW:
        plot_panels(np, plt, run, name("panels_first35s.png"), t[0], t[0] + FIRST_LAST_WINDOW,
                    f"first {FIRST_LAST_WINDOW:g} s")
        plot_panels(np, plt, run, name("panels_last35s.png"), run.t_end - FIRST_LAST_WINDOW, run.t_end,
                    f"last {FIRST_LAST_WINDOW:g} s")
        written += [name("panels_first35s.png"), name("panels_last35s.png")]
    plot_trajectory(np, plt, run, name("trajectory.png"))
    written.append(name("trajectory.png"))
    plot_solve_times(np, plt, [run], [run.controller], name("solve_time.png"), run.title())
    written.append(name("solve_time.png"))
    return written


def main(argv):
    args = parse_args(argv)
    if args.compare_only and not args.compare:
        print(f"{PROG}: error: --compare-only needs --compare OTHER_RUN_DIR", file=sys.stderr)
        return 2
    try:
        runs = [Run(d) for d in [args.run_dir] + args.compare]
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
    run = runs[0]
    try:
        if not args.compare_only:
            written += write_run_figures(np, plt, run, name)
        if len(runs) > 1:
            labels = unique_labels(runs)
            plot_solve_times(np, plt, runs, labels, name("solve_time_compare.png"),
                             "per-tick step time: " + " vs ".join(labels))
            written.append(name("solve_time_compare.png"))
    except OSError as e:
        print(f"{PROG}: error: cannot write {e.filename or out_dir}: {e.strerror}", file=sys.stderr)
        return 2
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    if not args.quiet:
        for w in written:
            print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
