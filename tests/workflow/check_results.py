#!/usr/bin/python3
"""Checks a benchmark output folder of the quick set (tests/workflow):
results.csv has one row per scene x planner with numbers in range,
results.md the planner table, figures/ both PNGs. With a second folder:
the deterministic columns of both results.csv agree (not plan_ms, wall_s).

usage: check_results.py OUT [OTHER_OUT]
Exit 1 with one line per problem on stderr.
"""

import csv
import os
import sys

problems = []
# The quick set's planners (bench/sets.yaml).
PLANNERS = ("tensor", "frontier", "harmonic", "potential", "nbv")


def check(ok, what):
    if not ok:
        problems.append(what)


def rows_of(out):
    path = os.path.join(out, "results.csv")
    if not os.path.exists(path):
        print("check_results: no %s" % path, file=sys.stderr)
        sys.exit(1)
    with open(path) as f:
        return list(csv.DictReader(f))


out = sys.argv[1]
rows = rows_of(out)
pairs = sorted((r["scene"], r["variant"]) for r in rows)
want = sorted((s, v) for s in ("small-1", "small-2")
              for v in PLANNERS)
check(pairs == want, "runs %s, expected %s" % (pairs, want))
for r in rows:
    c = float(r["coverage"])
    check(0.5 < c <= 1.0, "%s %s coverage %s" % (r["scene"], r["variant"], c))
    check(r["planner"] == r["variant"], "planner %s" % r["planner"])
    check(float(r["travel_m"]) >= 0 and float(r["plan_ms"]) > 0,
          "travel / plan_ms of %s %s" % (r["scene"], r["variant"]))
md = open(os.path.join(out, "results.md")).read()
check("## Planners (the paper's Table 3)" in md, "results.md lacks the table")
for v in PLANNERS:
    check("| %s |" % v in md, "results.md lacks planner " + v)
check("reproduce" in md, "results.md states no claim")
for png in ("coverage_vs_time.png", "bars.png"):
    p = os.path.join(out, "figures", png)
    check(os.path.exists(p) and open(p, "rb").read(4) == b"\x89PNG",
          "no figure " + png)
if len(sys.argv) > 2:
    other = rows_of(sys.argv[2])
    skip = {"plan_ms", "wall_s"}
    strip = lambda rs: [{k: v for k, v in r.items() if k not in skip}
                        for r in rs]
    check(strip(rows) == strip(other),
          "results.csv differs between %s and %s" % (out, sys.argv[2]))
for p in problems:
    print("check_results: " + p, file=sys.stderr)
sys.exit(1 if problems else 0)
