#!/usr/bin/python3
"""Tables and figures of the benchmark workflow (bench/Snakefile).

Reads results.csv (collect.py) and the per-run metrics.json files (for the
coverage curves) and writes
  results.md   markdown: the planners side by side (the paper's Table 3),
               the tensor ablations (Table 1, Fig. 14, 17, 18), every mean
               with its 95 % bootstrap confidence interval, and one line
               per claim of the paper saying whether it reproduces here;
  figures/     coverage_vs_time.png (mean strict coverage over time per
               variant, Fig. 16 style) and bars.png (T90, travel to 90 %,
               angular acceleration, final coverage per variant with CIs).
Bootstrap: 2000 resamples of the runs with replacement (numpy, fixed seed
1), the 2.5 and 97.5 percentiles of the resampled means; one run gives a
zero-width interval. Times to 90 / 99 % are averaged over the runs that
reached them ("n/N reached").

With --conformity conformity.csv (bench/conformity.sh rows, concatenated
by the workflow) results.md also gets Fig. 13's bottom row: the
topological conformity of TF, PF and GF to the ground-truth medial axis per
completeness level, means with the same bootstrap intervals over the
tensor runs, and the claim that TF conforms best at every level.

usage: report.py results.csv METRICS.json... --set NAME -o results.md
                 --figures DIR [--conformity conformity.csv]
"""

import argparse
import csv
import json
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's Table 3 (synthetic scenes, time and travel to full coverage).
PAPER_TABLE3 = [
    ("Ours (tensor field)", 3.0, 46),
    ("Bai et al. 2016", 6.1, 65),
    ("Vallve & Andrade-Cetto 2015", 7.3, 82),
    ("Charrow et al. 2015", 8.5, 104),
    ("Shade & Newman 2011 (harmonic)", 9.6, 127),
]
NUMERIC = ["coverage", "coverage_normal", "t90_s", "t99_s", "travel90_m",
           "travel99_m", "travel_m", "robot_time_s", "ang_acc",
           "degenerate_mean", "degenerate_max", "completeness", "accuracy_m",
           "plan_ms", "wall_s"]


def fail(path, what):
    print("report: error: %s: %s" % (path, what), file=sys.stderr)
    sys.exit(1)


def read_csv(path, what):
    """The rows of a CSV file as dicts; fails (one line) when it cannot be
    read or holds no `what`."""
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(path, str(e))
    if not rows:
        fail(path, "no " + what)
    return rows


def read_rows(path):
    rows = read_csv(path, "runs")
    for r in rows:
        for c in NUMERIC:
            r[c] = float(r[c]) if r.get(c, "") != "" else None
    return rows


def boot(values, n=2000, seed=1):
    """Mean and 95 % bootstrap interval of `values` (None when empty)."""
    v = np.array([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return None
    if v.size == 1:
        return v[0], v[0], v[0]
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, v.size, size=(n, v.size))].mean(axis=1)
    return v.mean(), np.percentile(means, 2.5), np.percentile(means, 97.5)


def fmt(stat, scale=1.0, digits=2):
    if stat is None:
        return "–"
    m, lo, hi = (x * scale for x in stat)
    return "%.*f [%.*f, %.*f]" % (digits, m, digits, lo, digits, hi)


def reached(rows, key):
    n = sum(1 for r in rows if r[key] is not None)
    return "%d/%d" % (n, len(rows))


def by_variant(rows):
    out = {}
    for r in rows:
        out.setdefault(r["variant"], []).append(r)
    return out


def claim(lines, text, ok, detail, a=None, b=None):
    """One line: the claim, whether the means agree with it, the numbers,
    and whether the two 95 % intervals `a`, `b` (boot()) are disjoint."""
    sig = ""
    if a is not None and b is not None:
        disjoint = a[2] < b[1] or b[2] < a[1]
        sig = "; the 95 %% intervals %s" % (
            "are disjoint" if disjoint else "overlap: not significant")
    lines.append("- %s: **%s** by the means (%s%s)." % (
        text, "reproduces" if ok else "does not reproduce", detail, sig))


KINDS = [("tensor", "TF"), ("potential", "PF"), ("gradient", "GF")]


def conformity_section(path, lines):
    """Fig. 13 (bottom row): a table of conformity per level and field kind
    over the tensor runs, and one claim line per level (appended to
    `lines`)."""
    rows = read_csv(path, "conformity rows")
    levels = sorted({float(r["level"]) for r in rows})
    md = ["\n## Topological conformity of TF, PF and GF (Fig. 13, bottom "
          "row)\n",
          "Skeleton path similarity (Bai & Latecki 2008; 1 = identical) of "
          "each field's topology to the medial axis of the ground-truth "
          "floor, on the partial floor maps of the tensor runs "
          "(bench/conformity.sh: the first map after the strict coverage "
          "reached the level x the run's final coverage). Means with 95 % "
          "bootstrap intervals over the runs; `coverage` is the strict "
          "coverage of the maps actually used.\n",
          "| level | runs | coverage % | TF | PF | GF |",
          "|---|---|---|---|---|---|"]
    for lv in levels:
        at = [r for r in rows if float(r["level"]) == lv]
        stats = {k: boot(float(r["similarity"]) for r in at if r["kind"] == k)
                 for k, _ in KINDS}
        cov = boot(float(r["coverage"]) for r in at if r["kind"] == "tensor")
        runs = sum(1 for r in at if r["kind"] == "tensor")
        md.append("| %g %% | %d | %s | %s | %s | %s |" % (
            100 * lv, runs, fmt(cov, 100, 1),
            *(fmt(stats[k], 1, 3) for k, _ in KINDS)))
        t = stats["tensor"]
        for k, name in KINDS[1:]:
            o = stats[k]
            if t is None or o is None:
                continue
            # One run has no interval to compare.
            claim(lines, "TF skeletons conform to the medial axis better "
                  "than %s at %g %% completeness (Fig. 13)" % (name, 100 * lv),
                  t[0] > o[0], "%.3f vs %.3f" % (t[0], o[0]),
                  t if runs > 1 else None, o if runs > 1 else None)
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("metrics", nargs="*")
    ap.add_argument("--set", default="?")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--conformity")
    a = ap.parse_args()
    rows = read_rows(a.results)
    groups = by_variant(rows)
    planners = [v for v in groups if "-" not in v]
    ablations = [v for v in groups if v.startswith("tensor-")]
    scenes = sorted({r["scene"] for r in rows})
    seeds = sorted({r["seed"] for r in rows})
    md = []
    md.append("# Benchmark results: set `%s`\n" % a.set)
    md.append("Written by `bench/report.py` from `results.csv` (%d runs: "
              "scenes %s; seeds %s). Means with 95 %% bootstrap confidence "
              "intervals over the runs (scenes x seeds). Strict coverage "
              "(no dilation, design.md §6). Times are simulated robot time."
              "\n" % (len(rows), ", ".join(scenes), ", ".join(seeds)))
    md.append("## Planners (the paper's Table 3)\n")
    md.append("| planner | runs | terminated | final coverage % | T90 min "
              "(reached) | travel to 90 % m | T99 min (reached) | travel to "
              "99 % m | travel m | ang. acc. rad/s² | planning ms/step |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for v in planners:
        g = groups[v]
        md.append("| %s | %d | %d | %s | %s (%s) | %s | %s (%s) | %s | %s | "
                  "%s | %s |" % (
                      v, len(g), sum(r["terminated"] == "True" for r in g),
                      fmt(boot(r["coverage"] for r in g), 100, 1),
                      fmt(boot(r["t90_s"] for r in g), 1 / 60), reached(g, "t90_s"),
                      fmt(boot(r["travel90_m"] for r in g), 1, 1),
                      fmt(boot(r["t99_s"] for r in g), 1 / 60), reached(g, "t99_s"),
                      fmt(boot(r["travel99_m"] for r in g), 1, 1),
                      fmt(boot(r["travel_m"] for r in g), 1, 1),
                      fmt(boot(r["ang_acc"] for r in g)),
                      fmt(boot(r["plan_ms"] for r in g), 1, 0)))
    md.append("\nThe paper's Table 3 (its synthetic scenes, time and travel "
              "to full coverage; other implementations, other scenes: a "
              "reference, not a like-for-like comparison):\n")
    md.append("| method | time min | travel m |")
    md.append("|---|---|---|")
    for name, t, d in PAPER_TABLE3:
        md.append("| %s | %.1f | %d |" % (name, t, d))
    if ablations:
        md.append("\n## Ablations of the tensor planner\n")
        md.append("| variant | runs | final coverage % | T90 min (reached) | "
                  "travel m | travel to 90 % m | ang. acc. rad/s² | "
                  "degenerate points / step | mesh completeness % |")
        md.append("|---|---|---|---|---|---|---|---|---|")
        for v in ["tensor"] + ablations:
            g = groups.get(v)
            if not g:
                continue
            md.append("| %s | %d | %s | %s (%s) | %s | %s | %s | %s | %s |" % (
                v, len(g), fmt(boot(r["coverage"] for r in g), 100, 1),
                fmt(boot(r["t90_s"] for r in g), 1 / 60), reached(g, "t90_s"),
                fmt(boot(r["travel_m"] for r in g), 1, 1),
                fmt(boot(r["travel90_m"] for r in g), 1, 1),
                fmt(boot(r["ang_acc"] for r in g)),
                fmt(boot(r["degenerate_mean"] for r in g), 1, 1),
                fmt(boot(r["completeness"] for r in g), 100, 1)))
    md.append("\nStop reasons: " + "; ".join(
        "%s: %s" % (v, ", ".join(sorted(
            "%s %s" % (r["scene"], r["stop_reason"]) for r in groups[v])))
        for v in planners + ablations) + ".")
    conformity_claims = []
    if a.conformity:
        md += conformity_section(a.conformity, conformity_claims)
    # Claims: compared by the means (and said so with the numbers).
    md.append("\n## The paper's claims on these runs\n")
    lines = []

    def mean(v, key):
        s = boot(r[key] for r in groups.get(v, []))
        return None if s is None else s[0]

    def ci(v, key):
        return boot(r[key] for r in groups.get(v, []))

    t = groups.get("tensor")
    if t:
        for v in planners:
            if v == "tensor":
                continue
            mt, mb = mean("tensor", "t90_s"), mean(v, "t90_s")
            if mt is not None and mb is not None:
                claim(lines, "tensor reaches 90 %% coverage sooner than %s "
                      "(Table 3)" % v, mt < mb,
                      "%.2f vs %.2f min" % (mt / 60, mb / 60),
                      ci("tensor", "t90_s"), ci(v, "t90_s"))
            ct, cb = mean("tensor", "coverage"), mean(v, "coverage")
            claim(lines, "tensor ends with more coverage than %s" % v,
                  ct > cb, "%.1f vs %.1f %%" % (100 * ct, 100 * cb),
                  ci("tensor", "coverage"), ci(v, "coverage"))
            at, ab = mean("tensor", "ang_acc"), mean(v, "ang_acc")
            claim(lines, "tensor paths are smoother than %s paths (Fig. 13)"
                  % v, at < ab, "mean |angular acceleration| %.3f vs %.3f "
                  "rad/s²" % (at, ab), ci("tensor", "ang_acc"),
                  ci(v, "ang_acc"))
        pairs = [("tensor-no-global-routing", "travel_m", "global routing "
                  "cuts travel (Table 1, Fig. 16)", "m", 1),
                 ("tensor-interp-linear", "ang_acc", "space-time "
                  "interpolation lowers angular acceleration (Fig. 14)",
                  "rad/s²", 1),
                 ("tensor-no-topo-control", "degenerate_mean", "topological "
                  "control removes degenerate points (Fig. 17)", "per step",
                  1)]
        for v, key, text, unit, _ in pairs:
            if v in groups:
                mt, mv = mean("tensor", key), mean(v, key)
                claim(lines, text, mt < mv, "%.3f with vs %.3f without %s" %
                      (mt, mv, unit), ci("tensor", key), ci(v, key))
        for v, text in [("tensor-fixed-camera", "camera optimisation raises "
                         "coverage (Fig. 18)"),
                        ("tensor-no-smoothing", "the smoothing terms keep "
                         "coverage (Fig. 18)")]:
            if v in groups:
                mt, mv = mean("tensor", "coverage"), mean(v, "coverage")
                claim(lines, text, mt >= mv, "%.1f vs %.1f %%" %
                      (100 * mt, 100 * mv), ci("tensor", "coverage"),
                      ci(v, "coverage"))
    lines += conformity_claims
    md += lines or ["- (no tensor runs in this set)"]
    md.append("\nFigures: `figures/coverage_vs_time.png`, `figures/bars.png`.")

    # Figures.
    os.makedirs(a.figures, exist_ok=True)
    curves = {}
    for p in a.metrics:
        try:
            with open(p) as f:
                m = json.load(f)
        except (OSError, ValueError) as e:
            fail(p, str(e))
        curves.setdefault(m["variant"], []).append(np.array(m["curve"]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v in sorted(curves):
        cs = curves[v]
        end = max(c[-1, 0] for c in cs)
        grid = np.linspace(0, end, 200)
        # A run that stopped keeps its final coverage.
        ys = [np.interp(grid, c[:, 0], c[:, 1], left=0.0, right=c[-1, 1])
              for c in cs]
        ax.plot(grid / 60, 100 * np.mean(ys, axis=0), label=v)
    ax.set_xlabel("robot time (min)")
    ax.set_ylabel("strict coverage (%)")
    ax.set_title("coverage over time (mean of the runs), set %s" % a.set)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "coverage_vs_time.png"), dpi=100)
    plt.close(fig)
    variants = planners + ablations
    panels = [("t90_s", "T90 (min)", 1 / 60), ("travel90_m",
              "travel to 90 % (m)", 1), ("ang_acc",
              "mean |ang. acc.| (rad/s²)", 1), ("coverage",
              "final coverage (%)", 100)]
    fig, axes = plt.subplots(1, 4, figsize=(14, 4))
    for ax, (key, label, scale) in zip(axes, panels):
        for k, v in enumerate(variants):
            s = boot(r[key] for r in groups[v])
            if s is None:
                continue
            m, lo, hi = (x * scale for x in s)
            ax.bar(k, m, color="C%d" % (k % 10))
            ax.errorbar(k, m, yerr=[[m - lo], [hi - m]], color="k",
                        capsize=3)
        ax.set_xticks(range(len(variants)))
        ax.set_xticklabels(variants, rotation=45, ha="right", fontsize=7)
        ax.set_title(label, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.figures, "bars.png"), dpi=100)
    plt.close(fig)

    d = os.path.dirname(os.path.abspath(a.output))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".results.")
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(md) + "\n")
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
