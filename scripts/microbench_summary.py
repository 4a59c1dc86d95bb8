#!/usr/bin/python3
"""Summary tables (markdown) of a rocket_microbench JSON file (scripts/bench.sh micro; docs/performance.md).

Usage: microbench_summary.py [--cpu] [--isa ISA] [--json FILE] MICRO.json
  --cpu      CPU time instead of wall time throughout
  --json FILE  also write the figures of the targets table as one JSON object (scripts/figures.py reads it)
  --isa ISA  instruction set of the flop bound: scalar, sse2, avx, avx2, avx512 (default: the build's, from
             the "isa" the benchmark records in its JSON context; avx2 when it records none)

Reads the median aggregates (--benchmark_repetitions R --benchmark_report_aggregates_only) and prints:
  * every kernel's median time (and its counters)
  * time per IPM iteration: slope of the k = 0 / 1 / 5 / 10 capped warm-started solves (least squares of
    time against k; k = 0 is the per-solve setup), and time / k at k = 10 (setup included)
  * Riccati factorization: median time, flops (analytic count, micro_kernels.hpp) and achieved GFLOP/s
    against the stated bound of the CPU for the build's ISA; its sizes (nx, nu, N) are those that reproduce
    the benchmark's flops counter
  * horizon sweep: RTI tick and full SQP against N, scaling exponent (least squares on log-log)
  * Ipopt on the same OCP and states: its worst (slowest) solve against the RTI tick, ratios
  * the issue's targets, met or missed by how much
"""

import json
import math
import re
import sys

# Peak flops per cycle without FMA (the host build keeps floating-point contraction off, cmake/HostArch.cmake):
# the AMD Zen cores of this machine issue two FP multiplies and two FP adds per cycle, on vectors of the ISA's
# width -> 4 x (doubles per vector) flop/cycle in double, twice that in float: SSE2 (128-bit) 8, AVX and AVX2
# (256-bit) 16, AVX-512 32 (a core that splits 512-bit operations in two, as Zen 4 does, peaks at 16 there).
# The clock is the nominal frequency /proc/cpuinfo reports. The host build is x86-64-v3 (AVX2) where the CPU
# has it, so avx2 is the default when the JSON does not say.
DOUBLES_PER_VECTOR = {"scalar": 1, "sse2": 2, "avx": 4, "avx2": 4, "avx512": 8}
DEFAULT_ISA = "avx2"


def peak_flop_per_cycle(isa):
    f64 = 4.0 * DOUBLES_PER_VECTOR[isa]
    return {"f64": f64, "f32": 2.0 * f64}


def isa_of_context(ctx):
    """The bound's ISA for the "isa" string micro_main.cpp records (None when absent or unknown)."""
    text = str(ctx.get("isa", "")).upper()
    if text.startswith("AVX-512") or text.startswith("AVX512"):
        return "avx512"
    if text.startswith("AVX2"):
        return "avx2"
    if text.startswith("AVX"):
        return "avx"
    if text.startswith("SSE2"):
        return "sse2"
    if text.startswith("SCALAR"):
        return "scalar"
    return None


def riccati_factorize_flops(nx, nu, horizon):
    """riccati_factorize_flops() of bench/microbench/micro_kernels.hpp, the count of its flops counter."""
    nz = nx + nu
    chol = sum(2 * j + 2 + (nu - 1 - j) * (2 * j + 1) for j in range(nu))
    tri = 2 * (nx * nu * (nu - 1) + nu * (nx + 1))
    stage_common = nx * nz * (2 * nx - 1) + nz * nz * (2 * nx) + chol + tri
    stage_p = nx * nx * (2 * nu) + 2 * nx * nx
    return horizon * stage_common + (horizon - 1) * stage_p


assert riccati_factorize_flops(6, 2, 100) == 156884  # the static_assert of micro_kernels.hpp


def riccati_sizes(flops):
    """(nx, nu, N) whose count is the flops counter: N = 100 (the landing's horizon) first, else the only one."""
    if not isinstance(flops, (int, float)) or flops != flops or flops <= 0:
        return None
    target = round(flops)
    for horizons in ((100,), range(1, 1001)):
        found = [(nx, nu, n) for n in horizons for nx in range(1, 33) for nu in range(1, 9)
                 if riccati_factorize_flops(nx, nu, n) == target]
        if len(found) == 1:
            return found[0]
        if found:
            return None
    return None


def cpu_mhz():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("cpu MHz"):
                    return float(line.split(":")[1])
    except OSError:
        pass
    return math.nan


TIME_FIELD = "real_time"  # --cpu: "cpu_time" (process CPU time: less sensitive to other processes' load)


def to_us(b):
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
    return b[TIME_FIELD] * scale


def fit_slope(xs, ys):
    n = len(xs)
    mx = sum(xs) / n
    my = sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    return sxy / sxx, my - sxy / sxx * mx


def main(argv):
    global TIME_FIELD
    isa_option = None
    json_out = None
    paths = []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--cpu":
            TIME_FIELD = "cpu_time"
        elif a == "--isa" or a.startswith("--isa="):
            value = a.split("=", 1)[1] if "=" in a else (args.pop(0) if args else "")
            if value not in DOUBLES_PER_VECTOR:
                print(f"--isa: one of {', '.join(DOUBLES_PER_VECTOR)} (got '{value}')", file=sys.stderr)
                return 2
            isa_option = value
        elif a == "--json" or a.startswith("--json="):
            json_out = a.split("=", 1)[1] if "=" in a else (args.pop(0) if args else "")
            if not json_out:
                print("--json: a file name", file=sys.stderr)
                return 2
        else:
            paths.append(a)
    if len(paths) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    with open(paths[0], encoding="utf-8") as f:
        doc = json.load(f)
    ctx = doc.get("context", {})
    isa = isa_option or isa_of_context(ctx) or DEFAULT_ISA
    isa_source = "--isa" if isa_option else ("the JSON context" if isa_of_context(ctx) else "the default")
    peak = peak_flop_per_cycle(isa)
    med = {}
    aggregated = any(b.get("run_type") == "aggregate" for b in doc["benchmarks"])
    for b in doc["benchmarks"]:
        if aggregated and b.get("aggregate_name") != "median":
            continue  # repetitions: the median of each benchmark only
        # Names without the "/iterations:N" of benchmarks with a fixed iteration count.
        med[re.sub(r"/iterations:\d+", "", b.get("run_name", b["name"]))] = b

    def get(name):
        return med.get(name)

    print(f"Context: {ctx.get('cpu_model', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
          f"ISA {ctx.get('isa', '?')}, flags `{ctx.get('cxx_flags', '?').strip()}`, "
          f"{ctx.get('library_build_type', '?')} libbenchmark, date {ctx.get('date', '?')}, "
          f"load average {ctx.get('load_avg', '?')}")
    print()
    print("| benchmark | median [us] | counters |")
    print("|---|---:|---|")
    skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "aggregate_name",
            "aggregate_unit", "iterations", "real_time", "cpu_time", "time_unit", "family_index",
            "per_family_instance_index", "error_occurred", "error_message"}
    for name, b in med.items():
        counters = ", ".join(f"{k} {v:.4g}" for k, v in b.items() if k not in skip and isinstance(v, (int, float)))
        print(f"| `{name}` | {to_us(b):.3f} | {counters} |")
    print()

    # Compact kernel table: one row per kernel, columns precision x sample tick.
    kernels = ["model_eval", "model_jacobian", "rk4_sensitivities", "riccati_factorize", "riccati_solve",
               "ipm_iterations/k:0", "ipm_iterations/k:10", "qp/warm:1", "qp/warm:0", "rti_prepare",
               "rti_feedback", "rti_tick", "full_sqp/warm:1", "full_sqp/warm:0"]
    print(f"Kernels, median {'CPU' if TIME_FIELD == 'cpu_time' else 'wall'} time [us] (iterations in brackets: qp_it, or sqp_it/qp_it for full_sqp):")
    print()
    print("| kernel | f64 t=2 | f64 t=10 | f64 t=20 | f32 t=2 | f32 t=10 | f32 t=20 |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for k in kernels:
        base, _, arg = k.partition("/")
        cells = []
        for prec in ("f64", "f32"):
            for t in (2, 10, 20):
                b = get(f"{prec}/{base}/t:{t}" + (f"/{arg}" if arg else ""))
                if not b:
                    cells.append("-")
                    continue
                us = to_us(b)
                txt = f"{us:.3f}" if us < 1 else f"{us:.2f}" if us < 100 else f"{us:.0f}"
                if "sqp_it" in b:
                    txt += f" ({b['sqp_it']:.0f}/{b['qp_it']:.0f}{'' if b.get('solved', 1) else ', not solved'})"
                elif "qp_it" in b:
                    txt += f" ({b['qp_it']:.0f})"
                cells.append(txt)
        print(f"| `{k}` | " + " | ".join(cells) + " |")
    print()

    results = {}
    # IPM iterations.
    print("Time per IPM iteration (warm start on the sample QP, iterations capped at k, tolerances 0):")
    print()
    print("| precision | t [s] | setup (k = 0) [us] | slope per iteration [us] | time / 10 at k = 10 [us] |")
    print("|---|---:|---:|---:|---:|")
    for prec in ("f64", "f32"):
        slopes = []
        for t in (2, 10, 20):
            pts = []
            for k in (0, 1, 5, 10):
                b = get(f"{prec}/ipm_iterations/t:{t}/k:{k}")
                if b:
                    pts.append((b.get("ipm_it", k) if k else 0, to_us(b)))
            if len(pts) >= 2:
                s, c = fit_slope([p[0] for p in pts], [p[1] for p in pts])
                k10 = [p for p in pts if p[0] >= 10]
                per10 = k10[0][1] / k10[0][0] if k10 else math.nan
                print(f"| {prec} | {t} | {pts[0][1]:.1f} | {s:.2f} | {per10:.2f} |")
                slopes.append(s)
        if slopes:
            results[f"{prec}_ipm_iter_us"] = sorted(slopes)[len(slopes) // 2]
    print()

    # Riccati.
    mhz = cpu_mhz()
    sizes = None
    for prec in ("f64", "f32"):
        for t in (2, 10, 20):
            b = get(f"{prec}/riccati_factorize/t:{t}")
            if b and sizes is None:
                sizes = riccati_sizes(b.get("flops"))
    if sizes:
        dims = f"N = {sizes[2]}, nx = {sizes[0]}, nu = {sizes[1]}"
    else:
        dims = "sizes not identified from its flops counter"
    print(f"Riccati factorization ({dims}; flops counted from riccati.hpp's loop); bound for {isa} "
          f"(from {isa_source}, no FMA): {peak['f64']:g} (f64) / {peak['f32']:g} (f32) flop/cycle x {mhz:.0f} MHz:")
    print()
    print("| precision | t [s] | factorize [us] | solve [us] | flops | GFLOP/s | bound GFLOP/s | of bound |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for prec in ("f64", "f32"):
        facs = []
        for t in (2, 10, 20):
            b = get(f"{prec}/riccati_factorize/t:{t}")
            s = get(f"{prec}/riccati_solve/t:{t}")
            if not b:
                continue
            us = to_us(b)
            flops = b.get("flops", math.nan)
            gf = flops / us * 1e-3
            bound = peak[prec] * mhz * 1e-3
            print(f"| {prec} | {t} | {us:.2f} | {to_us(s) if s else math.nan:.2f} | {flops:.0f} | {gf:.2f} | "
                  f"{bound:.1f} | {100 * gf / bound:.0f} % |")
            facs.append(us)
        if facs:
            results[f"{prec}_riccati_us"] = sorted(facs)[len(facs) // 2]
    print()

    # Sweep.
    print("Horizon sweep (double, h = 0.1 s, sample t = 10 s of a closed-loop flight with that horizon):")
    print()
    print("| N | RTI tick [us] | qp_it | full SQP (warm) [ms] | sqp_it | 10 IPM iterations [us] | Riccati factorization [us] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    ns, tick, full, ipm10, ric = [], [], [], [], []
    for n in (10, 25, 50, 100, 200):
        a = get(f"sweep/rti_tick/N:{n}")
        b = get(f"sweep/full_sqp/N:{n}")
        c = get(f"sweep/ipm_iterations_k10/N:{n}")
        d = get(f"sweep/riccati_factorize/N:{n}")
        if not a:
            continue
        ns.append(n)
        tick.append(to_us(a))
        full.append(to_us(b) if b else math.nan)
        ipm10.append(to_us(c) if c else math.nan)
        ric.append(to_us(d) if d else math.nan)
        print(f"| {n} | {to_us(a):.1f} | {a.get('qp_it', math.nan):.0f} | {(to_us(b) / 1e3) if b else math.nan:.2f} | "
              f"{b.get('sqp_it', math.nan) if b else math.nan:.0f} | {ipm10[-1]:.1f} | {ric[-1]:.2f} |")
    if len(ns) >= 2:
        lx = [math.log(n) for n in ns]
        e_tick, _ = fit_slope(lx, [math.log(v) for v in tick])
        results["exp_tick"] = e_tick
        ok_full = [(x, math.log(v)) for x, v in zip(lx, full) if v == v]
        e_full = fit_slope([p[0] for p in ok_full], [p[1] for p in ok_full])[0] if len(ok_full) >= 2 else math.nan
        results["exp_full"] = e_full
        # Per QP iteration (removes the iteration-count change between horizons).
        per_it = [(x, math.log(to_us(get(f"sweep/rti_tick/N:{n}")) / max(get(f"sweep/rti_tick/N:{n}").get("qp_it", 1), 1)))
                  for x, n in zip(lx, ns)]
        e_it = fit_slope([p[0] for p in per_it], [p[1] for p in per_it])[0]
        results["exp_tick_per_it"] = e_it

        def exp_of(vals):
            pts = [(x, math.log(v)) for x, v in zip(lx, vals) if v == v and v > 0]
            return fit_slope([p[0] for p in pts], [p[1] for p in pts])[0] if len(pts) >= 2 else math.nan

        results["exp_ipm10"] = exp_of(ipm10)
        results["exp_riccati"] = exp_of(ric)
        print()
        print(f"Scaling exponents (least squares of log time on log N): RTI tick {e_tick:.3f}, "
              f"RTI tick per QP iteration {e_it:.3f}, full SQP {e_full:.3f}, "
              f"10 IPM iterations {results['exp_ipm10']:.3f}, Riccati factorization {results['exp_riccati']:.3f}")
    print()

    # Ipopt.
    ip = {k: v for k, v in med.items() if k.startswith("ipopt/solve/")}
    if ip:
        print("Ipopt (IpoptLandingSolver, same N = 100 OCP, same states) against the firmware, same run:")
        print()
        print("| t [s] | Ipopt warm [ms] | it | Ipopt cold [ms] | it | RTI tick f64 [us] | warm / tick | cold / tick |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|")
        worst = 0.0
        for t in (2, 10, 20):
            w = get(f"ipopt/solve/t:{t}/warm:1")
            c = get(f"ipopt/solve/t:{t}/warm:0")
            r = get(f"f64/rti_tick/t:{t}")
            if not (w and c and r):
                continue
            worst = max(worst, to_us(w), to_us(c))
            print(f"| {t} | {to_us(w) / 1e3:.1f} | {w.get('ipopt_it', 0):.0f} | {to_us(c) / 1e3:.1f} | "
                  f"{c.get('ipopt_it', 0):.0f} | {to_us(r):.1f} | {to_us(w) / to_us(r):.0f}x | {to_us(c) / to_us(r):.0f}x |")
        ticks = [to_us(get(f"f64/rti_tick/t:{t}")) for t in (2, 10, 20) if get(f"f64/rti_tick/t:{t}")]
        if ticks and worst > 0:
            results["ipopt_worst_us"] = worst
            results["ipopt_ratio_vs_median_tick"] = worst / sorted(ticks)[len(ticks) // 2]
            results["ipopt_ratio_vs_slowest_tick"] = worst / max(ticks)
            warm_worst = max(to_us(get(f"ipopt/solve/t:{t}/warm:1")) for t in (2, 10, 20)
                             if get(f"ipopt/solve/t:{t}/warm:1"))
            results["ipopt_warm_worst_us"] = warm_worst
            print()
            print(f"Ipopt's worst solve {worst / 1e3:.1f} ms (worst warm {warm_worst / 1e3:.1f} ms); "
                  f"/ median RTI tick: {results['ipopt_ratio_vs_median_tick']:.0f}x, "
                  f"/ slowest RTI tick sample: {results['ipopt_ratio_vs_slowest_tick']:.0f}x; "
                  f"worst warm / slowest tick: {warm_worst / max(ticks):.0f}x")
        print()

    # Targets.
    print("Targets (docs/performance.md):")
    print()
    print("| target | measured | met |")
    print("|---|---:|---|")

    def row(name, value, limit, fmt, better="le"):
        if value is None or value != value:
            print(f"| {name} | n/a | - |")
            return
        ok = value <= limit if better == "le" else value >= limit
        print(f"| {name} | {fmt.format(value)} | {'yes' if ok else 'no (x{:.2f})'.format(value / limit if better == 'le' else limit / value)} |")

    row("IPM iteration <= 2 x 43 us (f64)", results.get("f64_ipm_iter_us"), 86.0, "{:.1f} us")
    row("Riccati factorization <= 2 x 24 us (f64)", results.get("f64_riccati_us"), 48.0, "{:.1f} us")
    row("scaling exponent of the RTI tick <= 1.1", results.get("exp_tick"), 1.1, "{:.3f}")
    row("scaling exponent per QP iteration (RTI tick / qp_it) <= 1.1", results.get("exp_tick_per_it"), 1.1, "{:.3f}")
    row("scaling exponent of 10 IPM iterations <= 1.1", results.get("exp_ipm10"), 1.1, "{:.3f}")
    row("Ipopt worst solve / median RTI tick >= 100", results.get("ipopt_ratio_vs_median_tick"), 100.0, "{:.0f}x",
        better="ge")
    if json_out:
        results["time_field"] = TIME_FIELD
        results["isa"] = isa
        results["f64_rti_tick_us"] = {str(t): to_us(get(f"f64/rti_tick/t:{t}"))
                                      for t in (2, 10, 20) if get(f"f64/rti_tick/t:{t}")}
        results["context"] = {k: ctx.get(k) for k in ("cpu_model", "num_cpus", "isa", "date", "load_avg")}
        with open(json_out, "w", encoding="utf-8") as f:
            json.dump({k: (None if isinstance(v, float) and v != v else v) for k, v in results.items()}, f,
                      indent=2)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
