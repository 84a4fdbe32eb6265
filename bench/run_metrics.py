#!/usr/bin/python3
"""Per-run metrics of the benchmark workflow (bench/Snakefile).

Reads one explore run folder (run.json, metrics.json: eval's metrics that
explore writes, timeline.csv) and writes one flat JSON object:

  scene, variant, planner, seed    what ran
  stop_reason, terminated          how it ended
  coverage                         final strict coverage [0, 1]
  coverage_normal                  final coverage with the normal tolerance
  t90_s, t99_s                     robot time (s) to 90 % / 99 % strict
                                   coverage (null: never reached)
  travel90_m, travel99_m           travel (m) to 90 % / 99 %
  travel_m, robot_time_s           totals
  ang_acc                          mean absolute angular acceleration of the
                                   base path (rad/s^2, eval's path metric)
  degenerate_mean, degenerate_max  degenerate points of the field per step
  completeness, accuracy_m         mesh: share of the scene within 5 cm of
                                   the mesh; mean distance mesh -> scene
  plan_ms                          mean planning time per step (field +
                                   path stages, ms; wall clock)
  wall_s                           the run's wall-clock time (s)
  curve                            [[t_s, coverage], ...] strict coverage
                                   over time, one point per time step
Wall-clock figures (plan_ms, wall_s) differ between re-runs; everything
else is deterministic.

usage: run_metrics.py RUN_DIR --scene S --variant V --seed N -o OUT.json
"""

import argparse
import csv
import json
import os
import sys
import tempfile


def fail(path, what):
    print("run_metrics: error: %s: %s" % (path, what), file=sys.stderr)
    sys.exit(1)


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(path, str(e))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--scene", required=True)
    ap.add_argument("--variant", required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    run = load_json(os.path.join(a.run, "run.json"))
    m = load_json(os.path.join(a.run, "metrics.json"))
    timeline = os.path.join(a.run, "timeline.csv")
    rows = []
    try:
        with open(timeline) as f:
            rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    except OSError as e:
        fail(timeline, str(e))
    if not rows:
        fail(timeline, "no time steps")
    cov = m["coverage"]
    rec = m.get("reconstruction") or {}
    deg = [int(r["degenerate_points"]) for r in rows]
    plan = [float(r["field_ms"]) + float(r["path_ms"]) for r in rows]
    out = {
        "scene": a.scene,
        "variant": a.variant,
        "planner": run.get("planner", "tensor"),
        "seed": a.seed,
        "stop_reason": run["stop_reason"],
        "terminated": bool(run["terminated"]),
        "coverage": cov["rate"],
        "coverage_normal": m["coverage_normal_tolerance"]["rate"],
        "t90_s": cov["time_to_90_s"],
        "t99_s": cov["time_to_99_s"],
        "travel90_m": cov["travel_to_90_m"],
        "travel99_m": cov["travel_to_99_m"],
        "travel_m": run["travel_m"],
        "robot_time_s": run["robot_time_s"],
        "ang_acc": m["path"]["mean_abs_angular_acceleration_rad_s2"],
        "degenerate_mean": sum(deg) / len(deg),
        "degenerate_max": max(deg),
        "completeness": (rec.get("completeness") or {}).get("within_fraction"),
        "accuracy_m": (rec.get("accuracy") or {}).get("mean_m"),
        "plan_ms": sum(plan) / len(plan),
        "wall_s": run.get("wall_time_s"),
        "curve": [[float(r["time_s"]), float(r["coverage"])] for r in rows],
    }
    # Atomic: a temporary file beside the target, renamed.
    d = os.path.dirname(os.path.abspath(a.output))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".metrics.")
    with os.fdopen(fd, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
