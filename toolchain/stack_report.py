#!/usr/bin/python3
"""Worst-case stack depth over a call graph from GCC's -fcallgraph-info=su files (.ci, one per object).

Usage: stack_report.py ROOT_REGEX BUDGET (FILE.ci | DIR)...   (a DIR is searched for *.ci)
Prints the deepest call chain from every function whose demangled name matches ROOT_REGEX and fails
when it exceeds BUDGET bytes. Functions without stack information (library code: libm, picolibc) count
as UNKNOWN_COST bytes and are listed; recursion (a cycle) is reported and fails the check. Calls through
function pointers are invisible to the graph (the only one in the control step is the injected clock).
"""
import glob
import os
import re
import sys

UNKNOWN_COST = 64  # [bytes] assumed for leaf library functions without .su data (e.g. sin, cos)

node_re = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')


def main():
    root_re, budget = re.compile(sys.argv[1]), int(sys.argv[2])
    files = []
    for a in sys.argv[3:]:
        files += sorted(glob.glob(os.path.join(a, "**", "*.ci"), recursive=True)) if os.path.isdir(a) else [a]
    cost, name, calls = {}, {}, {}
    for f in files:
        for line in open(f, errors="replace"):
            m = node_re.search(line)
            if m:
                title, label = m.group(1), m.group(2).split("\\n")
                name.setdefault(title, label[0])
                for part in label:
                    b = re.match(r"(\d+) bytes \((static|dynamic[^)]*)\)", part)
                    if b:
                        cost[title] = max(cost.get(title, 0), int(b.group(1)))
                continue
            m = edge_re.search(line)
            if m:
                calls.setdefault(m.group(1), set()).add(m.group(2))
    unknown, memo, cycles = set(), {}, []

    def depth(fn, stack):
        if fn in memo:
            return memo[fn]
        if fn in stack:
            cycles.append(fn)
            return 0, [fn]
        own = cost.get(fn)
        if own is None:
            unknown.add(name.get(fn, fn))
            own = UNKNOWN_COST
        best, chain = 0, []
        stack.add(fn)
        for callee in calls.get(fn, ()):
            d, c = depth(callee, stack)
            if d > best:
                best, chain = d, c
        stack.discard(fn)
        memo[fn] = (own + best, [fn] + chain)
        return memo[fn]

    roots = [t for t in name if root_re.search(name[t]) and t in cost]
    if not roots:
        print("stack_report: no function matches %r" % sys.argv[1])
        return 1
    worst = max((depth(r, set()) for r in roots), key=lambda x: x[0])
    print("worst-case stack from %s: %d bytes (budget %d)" % (name[worst[1][0]], worst[0], budget))
    for fn in worst[1]:
        print("  %6s  %s" % (cost.get(fn, "?"), name.get(fn, fn)[:150]))
    if unknown:
        print("counted as %d bytes each (no stack data): %s" % (UNKNOWN_COST, ", ".join(sorted(unknown))[:400]))
    if cycles:
        print("recursion through: %s" % ", ".join(sorted(set(cycles)))[:400])
    ok = worst[0] <= budget and not cycles
    print("%d passed, %d failed" % (1 if ok else 0, 0 if ok else 1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
