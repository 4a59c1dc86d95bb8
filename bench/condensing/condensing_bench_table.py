#!/usr/bin/python3
"""Markdown table of qp_condensing_bench medians (docs/condensing.md).

  qp_condensing_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true \
      --benchmark_format=json > bench.json
  condensing_bench_table.py bench.json
"""
import json
import sys


def main(path):
    with open(path) as f:
        data = json.load(f)
    med = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        kind, solver, n = b["run_name"].split("/")
        med[(int(n.split("=")[1]), solver, kind)] = b
    order = ["stagewise", "partial2", "partial4", "partial5", "partial10", "full"]
    print("| N | solver | cold [us] | cold it | per it [us] | setup [us] | warm [us] | warm it | cold wall [us] | warm wall [us] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in sorted({k[0] for k in med}, reverse=True):
        for s in order:
            if (n, s, "cold") not in med:
                continue
            c, w, st = med[(n, s, "cold")], med[(n, s, "warm")], med[(n, s, "setup")]
            it = c["qp_iters"]
            per = (c["cpu_time"] - st["cpu_time"]) / it if it > 0 else float("nan")
            ok = "" if c["solved"] == 1 and w["solved"] == 1 else " (not solved)"
            print(f"| {n} | {s}{ok} | {c['cpu_time']:.0f} | {it:.0f} | {per:.1f} | {st['cpu_time']:.0f} | "
                  f"{w['cpu_time']:.0f} | {w['qp_iters']:.0f} | {c['real_time']:.0f} | {w['real_time']:.0f} |")
    ctx = data.get("context", {})
    print(f"\n{ctx.get('date', '')}, {ctx.get('num_cpus', '?')} CPUs @ {ctx.get('mhz_per_cpu', '?')} MHz, "
          f"load avg {ctx.get('load_avg', '?')}, library build {ctx.get('library_build_type', '?')}")


if __name__ == "__main__":
    main(sys.argv[1])
