#!/usr/bin/env python3
"""Renders docs/figures.md from the results scripts/figures.sh saved (JSON of rocketsim simulate, optimal,
montecarlo, verify and bench, of scripts/callgrind-tick.sh and scripts/microbench_summary.py; the text summary
of bench/full_sqp_cold_starts). Every number on the page comes from those files; a result that was not run is
reported as not run.

Usage: scripts/figures.py RESULTS_DIR [--out FILE]   (default: print to stdout)
"""
import argparse
import json
import re
import sys
from pathlib import Path


def load(path):
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        return None


def fmt(v):
    """Four significant digits; thousands grouped with a space; integers as they are."""
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float) and v.is_integer() and abs(v) < 1e15:
        v = int(v)
    if isinstance(v, int):
        return f"{v:,}".replace(",", " ")
    if abs(v) >= 1000.0:
        return f"{v:,.0f}".replace(",", " ")
    return f"{v:.4g}"


def pct(n, d):
    return f"{n} of {d} ({100.0 * n / d:.1f} %)" if d else "–"


def met(ok):
    return "met" if ok else "**not met**"


def table(rows, header):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def touchdown_state(td):
    return (f"{fmt(td.get('x_err'))} m, {fmt(td.get('vx'))} m/s, {fmt(td.get('vy'))} m/s, "
            f"{fmt(td.get('alpha'))} rad")


def landing_section(d, opt):
    lines = ["## Reference landing", "",
             "`rocketsim simulate --json` (built-in reference scenario, `rti` controller, RK4 plant, 50 Hz).", ""]
    if d is None:
        return lines + ["Not run.", ""]
    td = d.get("touchdown") or {}
    fuel = d.get("fuel_impulse")
    rows = [
        ["outcome", d.get("outcome"), ""],
        ["touchdown t [s]", fmt(td.get("t")), "≤ 22 s: " + met(td.get("t", 1e9) <= 22.0)],
        ["touchdown x − x_pad, vx, vy, α", touchdown_state(td), "inside the scenario's tolerances"],
        ["thrust impulse ∫F dt [N s]", fmt(fuel), ""],
    ]
    if opt and opt.get("solved") and fuel:
        ratio = fuel / opt["fuel_impulse"]
        rows.append(["… against `rocketsim optimal`", f"{ratio:.2f}×", "≤ 1.2×: " + met(ratio <= 1.2)])
    flight = (opt or {}).get("flight_rows") or {}
    if flight.get("solved") and fuel:
        rows.append(["… against its optimum with every flight row", f"{fuel / flight['fuel_impulse']:.2f}×", ""])
    rows += [
        ["nozzle reversals, total variation [rad]", f"{d.get('nozzle_reversals')}, {fmt(d.get('nozzle_total_variation'))}",
         "total variation ≤ 4 rad: " + met(d.get("nozzle_total_variation", 1e9) <= 4.0)],
        ["ticks at the QP iteration cap", d.get("qp_cap_ticks"), "0: " + met(d.get("qp_cap_ticks", 1) == 0)],
    ]
    it = d.get("iterations") or {}
    rows.append(["IPM iterations per tick: median, p99, max", f"{fmt(it.get('median'))}, {fmt(it.get('p99'))}, "
                 f"{fmt(it.get('max'))}", ""])
    # Targets of docs/tick-contract.md ("Host figures"), wall clock on this machine.
    for key, name, med_max, top_max, top in (("solve_us", "tick (prepare + feedback) [µs]", 300.0, 1000.0, "max"),
                                             ("feedback_us", "feedback [µs]", 5.0, 20.0, "p99")):
        s = d.get(key) or {}
        ok = s.get("median", 1e9) <= med_max and s.get(top, 1e9) <= top_max
        rows.append([f"{name}: median, p99, max", f"{fmt(s.get('median'))}, {fmt(s.get('p99'))}, {fmt(s.get('max'))}",
                     f"median ≤ {fmt(med_max)}, {top} ≤ {fmt(top_max)} (wall clock, this machine): " + met(ok)])
    lines += table(rows, ["figure", "value", "target"])
    lines += ["", "![The reference landing](figures/landing-trajectory.png)", ""]
    return lines


def paper_section(d):
    lines = ["## The seed paper's formulation", "",
             "`rocketsim simulate --controller paper --json`: the seed paper's problem as printed (N = 5 intervals "
             "of 0.02 s, input bounds only; `docs/results.md`), same start, plant and rate.", ""]
    if d is None:
        return lines + ["Not run.", ""]
    td = d.get("touchdown") or {}
    rows = [
        ["outcome", d.get("outcome")],
        ["touchdown t [s]", fmt(td.get("t"))],
        ["touchdown x − x_pad, vx, vy, α", touchdown_state(td)],
        ["thrust impulse ∫F dt [N s]", fmt(d.get("fuel_impulse"))],
        ["status counts", ", ".join(f"{k} {v}" for k, v in (d.get("status_counts") or {}).items() if v)],
    ]
    lines += table(rows, ["figure", "value"])
    lines += ["", "![The seed paper's formulation](figures/paper-trajectory.png)", ""]
    return lines


def optimal_section(opt):
    lines = ["## Fuel-optimal reference", "",
             "`rocketsim optimal --json`: the open-loop optimum from the reference start with the flight "
             "formulation's touchdown rows and the thrust margin, the bare bound (input bounds only), and the "
             "optimum that keeps every row of the flight plan (also the glide-slope cone and the lateral-speed "
             "limit).", ""]
    if opt is None:
        return lines + ["Not run.", ""]
    rows = []
    for name, o in (("with the touchdown rows and margin", opt), ("bare bound", opt.get("bare")),
                    ("with every flight row and margin", opt.get("flight_rows"))):
        if o:
            rows.append([name, o.get("status"), fmt(o.get("fuel_impulse")), fmt(o.get("touchdown_t")),
                         fmt(o.get("thrust_max_used"))])
    return lines + table(rows, ["problem", "status", "∫F dt [N s]", "touchdown t [s]", "thrust max [N]"]) + [""]


def campaign_section(runs_dir, names):
    lines = ["## Monte Carlo campaigns", "",
             "`rocketsim montecarlo --campaign NAME --runs N --json` (campaigns: `docs/cli.md`; `stretch-random`: "
             "`stretch` without its corners and the reference start, as `scripts/figures.sh` writes it).", ""]
    rows = []
    for name, target in names:
        d = load(runs_dir / f"campaign-{name}.json")
        if d is None:
            rows.append([f"`{name}`", "not run", "", "", "", ""])
            continue
        p99 = d.get("touchdown_abs_p99") or {}
        t = d.get("touchdown_t") or {}
        share = d["landed"] / d["runs"] if d["runs"] else 0.0
        goal = ""
        if target:
            goal = f"≥ {target:g} %: " + met(100.0 * share >= target)
        rows.append([f"`{name}`", pct(d["landed"], d["runs"]),
                     ", ".join(f"{k} {v}" for k, v in d.get("outcomes", {}).items() if v),
                     f"{fmt(p99.get('x_err'))} m, {fmt(p99.get('vx'))} m/s, {fmt(p99.get('vy'))} m/s, "
                     f"{fmt(p99.get('alpha'))} rad", fmt(t.get("median")), goal])
    return lines + table(rows, ["campaign", "landed", "outcomes", "touchdown p99 of x err, vx, vy, α (absolute)",
                                "touchdown t median [s]", "target"]) + [""]


def verify_section(d):
    lines = ["## Verification against Ipopt", "",
             "`rocketsim verify --json` (criteria: `docs/verification.md`).", ""]
    if d is None:
        return lines + ["Not run.", ""]
    n = d["samples"]
    same = d.get("same_minimum", 0)
    rows = [
        ["samples", n, ""],
        ["agree / local minima (Ipopt lower) / disagree",
         f"{d['agree']} / {d['local_minima']} ({d['local_minima_ipopt_lower']}) / {d['disagree']}", ""],
        ["SQP converged, Ipopt converged", f"{d['sqp_converged']}, {d['ipopt_converged']}", ""],
        ["cross-certified", pct(d["cross_certified"], n), "≥ 99 %: " + met(d["cross_certified"] >= 0.99 * n)],
        ["no worse minimum", pct(d["no_worse"], n), "≥ 95 %: " + met(d["no_worse"] >= 0.95 * n)],
        ["same minimum; of those agreeing", f"{same}; {pct(d['same_minimum_agree'], same)}",
         "≥ 99 %: " + met(same > 0 and d["same_minimum_agree"] >= 0.99 * same)],
        ["solve time median: SQP, Ipopt [ms]", f"{fmt(d['sqp_us_median'] / 1e3)}, {fmt(d['ipopt_us_median'] / 1e3)}",
         "wall clock, this machine"],
    ]
    return lines + table(rows, ["figure", "value", "target"]) + [""]


def cold_start_section(path):
    lines = ["## Full-mode SQP from cold starts", "",
             "`bench/full_sqp_cold_starts 200 7 200`: the envelope-test starts, the reference start and 200 random "
             "envelope starts, KKT 1e-8 within 200 SQP iterations.", ""]
    try:
        text = path.read_text()
    except FileNotFoundError:
        return lines + ["Not run.", ""]
    m = re.search(r"converged (\d+) of (\d+) \(cap (\d+)\); iterations of the converged: median (\S+), max (\S+)", text)
    if not m:
        return lines + ["Its summary line was not found.", ""]
    conv, total = int(m.group(1)), int(m.group(2))
    rows = [["converged", pct(conv, total), "≥ 99 %: " + met(conv >= 0.99 * total)],
            ["SQP iterations of the converged: median, max", f"{m.group(4)}, {m.group(5).rstrip(';')}", ""]]
    return lines + table(rows, ["figure", "value", "target"]) + [""]


def closed_loop_section(d):
    lines = ["## Closed loop against Ipopt every tick", "",
             "`rocketsim verify --samples 1 --random 0 --closed-loop --json`: the reference landing flown by `rti` "
             "and by `ipopt` (the same formulation solved to convergence by Ipopt at every tick).", ""]
    cl = (d or {}).get("closed_loop")
    if not cl:
        return lines + ["Not run.", ""]
    dev = cl.get("max_position_deviation")
    ip = cl.get("ipopt_iterations") or {}
    rows = [["outcomes: rti, ipopt", f"{cl.get('rti_outcome')}, {cl.get('ipopt_outcome')}", ""],
            ["largest position deviation [m], at t [s]", f"{fmt(dev)}, {fmt(cl.get('max_deviation_t'))}",
             "≤ 0.5 m: " + met(dev is not None and dev <= 0.5)],
            ["Ipopt iterations per tick: median, max", f"{fmt(ip.get('median'))}, {fmt(ip.get('max'))}", ""],
            ["step time median: Ipopt solve [ms], RTI feedback [µs]",
             f"{fmt((cl.get('ipopt_solve_us') or {}).get('median', 0.0) / 1e3)}, "
             f"{fmt((cl.get('rti_solve_us') or {}).get('median'))}", "wall clock, this machine"]]
    return lines + table(rows, ["figure", "value", "target"]) + [""]


def performance_section(callgrind, micro, bench):
    lines = ["## Performance", "",
             "The groups of `docs/performance.md` (targets and method there): instructions per tick "
             "(`scripts/callgrind-tick.sh --twice --json`, the reference landing, machine independent), the "
             "microbenchmarks (`rocket_microbench`, medians of 5 repetitions, summarised by "
             "`scripts/microbench_summary.py`) and the real-time loop (`rocketsim bench --ticks 3000`, idle, "
             "default scheduler).", ""]
    rows = []
    if callgrind:
        ipt = callgrind.get("instructions_per_tick") or {}
        rows.append(["instructions per tick: median, p99, max", f"{fmt(ipt.get('median'))}, {fmt(ipt.get('p99'))}, "
                     f"{fmt(ipt.get('max'))}", "second run identical: " + fmt(callgrind.get("identical_second_run"))])
    else:
        rows.append(["instructions per tick", "not run", ""])
    if micro:
        def mrow(name, key, unit, limit, better="le"):
            v = micro.get(key)
            if v is None:
                rows.append([name, "not measured", ""])
                return
            ok = v <= limit if better == "le" else v >= limit
            rows.append([name, f"{fmt(v)}{unit}", f"{'≤' if better == 'le' else '≥'} {fmt(limit)}{unit}: " + met(ok)])
        mrow("time per IPM iteration, f64 [µs]", "f64_ipm_iter_us", "", 86.0)
        mrow("Riccati factorization, f64 [µs]", "f64_riccati_us", "", 48.0)
        mrow("scaling exponent of the RTI tick in N", "exp_tick", "", 1.1)
        mrow("Ipopt's slowest solve / median RTI tick", "ipopt_ratio_vs_median_tick", "×", 100.0, better="ge")
        ticks = micro.get("f64_rti_tick_us") or {}
        if ticks:
            rows.append(["RTI tick on the samples t = 2, 10, 20 s [µs]",
                         ", ".join(fmt(ticks[k]) for k in sorted(ticks, key=float)), "wall clock, this machine"])
    else:
        rows.append(["microbenchmarks", "not run", ""])
    if bench:
        s = bench.get("solve_us") or {}
        f = bench.get("feedback_us") or {}
        rows.append(["real-time loop: tick median, p99, max [µs]", f"{fmt(s.get('median'))}, {fmt(s.get('p99'))}, "
                     f"{fmt(s.get('max'))}", "median ≤ 500 µs, max ≤ 2 ms: "
                     + met(s.get("median", 1e9) <= 500.0 and s.get("max", 1e9) <= 2000.0)])
        rows.append(["real-time loop: feedback median, p99, max [µs]",
                     f"{fmt(f.get('median'))}, {fmt(f.get('p99'))}, {fmt(f.get('max'))}", "wall clock, this machine"])
        rows.append(["real-time loop: ticks, deadline misses", f"{fmt(bench.get('ticks'))}, "
                     f"{fmt(bench.get('deadline_misses'))}", ""])
    else:
        rows.append(["real-time loop", "not run", ""])
    return lines + table(rows, ["figure", "value", "target"]) + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("--out", type=Path)
    a = ap.parse_args()
    machine = load(a.results / "machine.json") or {}
    opt = load(a.results / "optimal.json")
    lines = ["# Figures", "",
             "Generated by `scripts/figures.sh` from its runs; do not edit by hand. "
             f"Revision {machine.get('revision', '?')}, {machine.get('date', '?')}, "
             f"{machine.get('cpu', '?')} ({machine.get('cores', '?')} cores, load average at the start "
             f"{machine.get('loadavg_start', '?')}); {machine.get('runs', '?')} runs per campaign."
             + (" Quick run: the campaigns, the verification, the cold starts and the performance groups were not run."
                if machine.get("quick") else ""),
             "Times are wall clock on this machine, comparable only within one run of the script.", ""]
    lines += landing_section(load(a.results / "landing.json"), opt)
    lines += paper_section(load(a.results / "paper.json"))
    lines += optimal_section(opt)
    lines += campaign_section(a.results, [("nominal", 100.0), ("stretch", None), ("stretch-random", 99.0),
                                          ("noise", None), ("mass", 100.0), ("wind", None)])
    lines += verify_section(load(a.results / "verify.json"))
    lines += closed_loop_section(load(a.results / "verify-closed-loop.json"))
    lines += cold_start_section(a.results / "full_sqp_cold_starts.txt")
    lines += performance_section(load(a.results / "callgrind.json"), load(a.results / "micro.json"),
                                 load(a.results / "bench-idle.json"))
    text = "\n".join(lines).rstrip() + "\n"
    if a.out:
        a.out.write_text(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
