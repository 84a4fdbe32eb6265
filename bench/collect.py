#!/usr/bin/python3
"""One results.csv from the per-run metrics.json files (bench/Snakefile):
one row per run, the scalar fields of run_metrics.py (not the curve), rows
sorted by scene, variant and seed. Empty cells for metrics a run did not
reach (t99_s of a run that stopped below 99 %).

usage: collect.py METRICS.json... -o results.csv
"""

import argparse
import csv
import json
import os
import sys
import tempfile

COLUMNS = ["scene", "variant", "planner", "seed", "stop_reason", "terminated",
           "coverage", "coverage_normal", "t90_s", "t99_s", "travel90_m",
           "travel99_m", "travel_m", "robot_time_s", "ang_acc",
           "degenerate_mean", "degenerate_max", "completeness", "accuracy_m",
           "plan_ms", "wall_s"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("metrics", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    rows = []
    for p in a.metrics:
        try:
            with open(p) as f:
                rows.append(json.load(f))
        except (OSError, ValueError) as e:
            print("collect: error: %s: %s" % (p, e), file=sys.stderr)
            sys.exit(1)
    rows.sort(key=lambda r: (r["scene"], r["variant"], r["seed"]))
    d = os.path.dirname(os.path.abspath(a.output))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".results.")
    with os.fdopen(fd, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow(["" if r.get(c) is None else
                        (repr(r[c]) if isinstance(r[c], float) else r[c])
                        for c in COLUMNS])
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
