#!/usr/bin/env python3
"""Plots of bench_mbm's records (Python 3 + matplotlib, Debian python3-matplotlib).

  mbm_plots.py --json mbm.json [--json more.json ...] --out docs/ [--prefix mbm]
               [--markdown tables.md]      (a .json.gz is read as it is)

writes
  <prefix>_solved_vs_time.png  per class: the share of problems solved (and re-checked) within
                               time t, one line per planner (log time axis; the budget as a
                               vertical line)
  <prefix>_checks.png          per class: collision checks per run (median, with the 25-75 %
                               range), pcaprm's strategies and OMPL's planners side by side
and with --markdown FILE the tables of docs/mbm.md (per class and planner; the best per class).

Several --json files (e.g. the shards of one run, or runs with different planners) are read
as one set of records; a (planner, problem, run) that occurs twice is an error.
"""
import argparse
import gzip
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plots import save_atomically  # noqa: E402


def read(files):
    runs, budget, seen = [], None, set()
    for f in files:
        with (gzip.open(f, "rt", encoding="utf-8") if f.endswith(".gz")
              else open(f, encoding="utf-8")) as fh:
            d = json.load(fh)
        budget = d["config"]["time"] if budget is None else budget
        for r in d["runs"]:
            key = (r["planner"], r["problem"], r["run"])
            if key in seen:
                sys.exit(f"mbm_plots.py: {f}: {key} occurs twice")
            seen.add(key)
            runs.append(r)
    return runs, budget


def order(names):
    """pcaprm's planners first (in the order given), then OMPL's."""
    return [n for n in names if not n.startswith("ompl")] + [n for n in names if n.startswith("ompl")]


def style(name):
    if name.startswith("ompl"):
        return {"linestyle": "--"}
    return {"linestyle": "-"} if "lean" not in name else {"linestyle": ":"}


def solved_vs_time(runs, budget, out):
    by = defaultdict(list)
    names, classes = [], []
    for r in runs:
        if r["planner"] not in names:
            names.append(r["planner"])
        if r["class"] not in classes:
            classes.append(r["class"])
        by[(r["class"], r["planner"])].append(r["time_s"] if r["solved"] else math.inf)
    names = order(names)
    cols = 4
    rows = math.ceil((len(classes) + 1) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False)
    for i, cls in enumerate(classes + ["all"]):
        ax = axes[i // cols][i % cols]
        for k, n in enumerate(names):
            times = []
            for c in classes:
                if cls in ("all", c):
                    times += by.get((c, n), [])
            if not times:
                continue
            ok = sorted(t for t in times if math.isfinite(t))
            xs = [1e-4] + ok + [budget]
            ys = [0] + [(k + 1) / len(times) for k in range(len(ok))] + [len(ok) / len(times)]
            ax.step(xs, ys, where="post", label=n, color=plt.cm.tab20(k % 20), **style(n))
        ax.axvline(budget, color="grey", linewidth=0.8)
        ax.set_xscale("log")
        ax.set_xlim(1e-3, budget * 1.5)
        ax.set_ylim(0, 1.02)
        ax.set_title(cls)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("solved and re-checked")
        ax.grid(True, which="both", alpha=0.3)
    for j in range(len(classes) + 1, rows * cols):
        axes[j // cols][j % cols].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", fontsize=8, ncol=min(7, len(labels)))
    fig.suptitle("MotionBenchMaker (Panda): share solved within time t, "
                 f"{budget:g} s budget, one thread per run")
    fig.tight_layout(rect=(0, 0.04 * math.ceil(len(labels) / 7) + 0.02, 1, 1))
    save_atomically(fig, out)


def checks(runs, out):
    by = defaultdict(list)
    names, classes = [], []
    for r in runs:
        if r["planner"] not in names:
            names.append(r["planner"])
        if r["class"] not in classes:
            classes.append(r["class"])
        by[(r["class"], r["planner"])].append(r["collision_checks"])
    names = order(names)

    def q(v, p):
        v = sorted(v)
        return v[min(len(v) - 1, int(p * (len(v) - 1) + 0.5))]

    fig, ax = plt.subplots(figsize=(16, 5))
    width = 0.8 / len(names)
    for k, n in enumerate(names):
        xs, med, lo, hi = [], [], [], []
        for i, c in enumerate(classes):
            v = by.get((c, n))
            if not v:
                continue
            xs.append(i + (k - len(names) / 2 + 0.5) * width)
            m = q(v, 0.5)
            med.append(m)
            lo.append(m - q(v, 0.25))
            hi.append(q(v, 0.75) - m)
        ax.bar(xs, med, width, yerr=[lo, hi], label=n, capsize=1.5, color=plt.cm.tab20(k % 20),
               hatch="//" if n.startswith("ompl") else None)
    ax.set_xticks(range(len(classes)))
    ax.set_xticklabels(classes, rotation=15)
    ax.set_yscale("log")
    ax.set_ylabel("collision checks per run (median, 25-75 %)")
    ax.legend(fontsize=7, ncol=min(7, len(names)), loc="upper center", bbox_to_anchor=(0.5, -0.12))
    ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    save_atomically(fig, out)


def quantile(v, q):
    """As bench_runner.hpp's quantile: linear between order statistics, inf when it reaches a
    failed run (failed runs count as infinite times)."""
    if not v:
        return math.nan
    v = sorted(v)
    pos = q * (len(v) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    frac = pos - lo
    if frac == 0 or v[hi] == v[lo]:
        return v[lo]
    if math.isinf(v[hi]):
        return v[hi]
    return v[lo] + frac * (v[hi] - v[lo])


def ms(x):
    return "-" if not math.isfinite(x) else (f"{1e3 * x:.1f}" if x < 10 else f"{x:.1f} s")


def markdown(runs, out):
    names, classes = [], []
    for r in runs:
        if r["planner"] not in names:
            names.append(r["planner"])
        if r["class"] not in classes:
            classes.append(r["class"])
    names = order(names)
    cells = defaultdict(list)
    for r in runs:
        cells[(r["class"], r["planner"])].append(r)
        cells[("all", r["planner"])].append(r)
    lines = []

    def stats(rs):
        t = [r["time_s"] if r["solved"] else math.inf for r in rs]
        solved = [r for r in rs if r["solved"]]
        checks = [r["collision_checks"] for r in rs]
        cps = [r["collision_checks"] / r["collision_time_s"] for r in rs if r["collision_time_s"] > 0]
        failed_check = sum(1 for r in rs if r["status"] != "refused" and r["path_waypoints"] > 0
                           and not r["verified"])
        return {
            "solved": len(solved), "runs": len(rs), "median": quantile(t, 0.5),
            "p95": quantile(t, 0.95), "max": max((r["time_s"] for r in solved), default=math.nan),
            "checks": quantile(checks, 0.5), "cps": quantile(cps, 0.5),
            "len_raw": quantile([r["path_length_raw"] for r in solved], 0.5),
            "len": quantile([r["path_length"] for r in solved], 0.5),
            "failed_check": failed_check,
        }

    for cls in classes + ["all"]:
        lines += [f"**{cls}**", "",
                  "| planner | solved | median | p95 | max | checks | checks/s | failed re-check |"
                  " length raw -> shortcut |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for n in names:
            rs = cells.get((cls, n))
            if not rs:
                continue
            s = stats(rs)
            lines.append(f"| {n} | {s['solved']}/{s['runs']} | {ms(s['median'])} | {ms(s['p95'])} |"
                         f" {ms(s['max'])} | {s['checks']:,.0f} | {s['cps']:,.0f} |"
                         f" {s['failed_check']} | {s['len_raw']:.2f} -> {s['len']:.2f} |")
        lines.append("")
    lines += ["**Best per class** (most solved, then the lowest median; ratio = OMPL's median / "
              "pcaprm's, from the same run)", "",
              "| class | pcaprm | solved | median | OMPL | solved | median | ratio |",
              "|---|---|---|---|---|---|---|---|"]
    best_total = [0, 0]
    pooled = []
    for cls in classes:
        best = {}
        for n in names:
            rs = cells.get((cls, n))
            if not rs:
                continue
            side = "ompl" if n.startswith("ompl") else "pcaprm"
            s = stats(rs)
            key = (-s["solved"], s["median"])
            if side not in best or key < best[side][0]:
                best[side] = (key, n, s)
        b0, b1 = best.get("pcaprm"), best.get("ompl")
        if b0:
            best_total[0] += b0[2]["solved"]
            best_total[1] += b0[2]["runs"]
            pooled += [r["time_s"] if r["solved"] else math.inf for r in cells[(cls, b0[1])]]
        ratio = b1[2]["median"] / b0[2]["median"] if b0 and b1 else math.nan
        lines.append(
            f"| {cls} | {b0[1] if b0 else '-'} | {b0[2]['solved'] if b0 else 0}/{b0[2]['runs'] if b0 else 0}"
            f" | {ms(b0[2]['median']) if b0 else '-'} | {b1[1] if b1 else '-'} |"
            f" {b1[2]['solved'] if b1 else 0}/{b1[2]['runs'] if b1 else 0} |"
            f" {ms(b1[2]['median']) if b1 else '-'} | {ratio:.2f} |")
    lines += ["", f"pcaprm's best configuration per class: {best_total[0]} of {best_total[1]} "
              f"solved and re-checked; pooled median time {ms(quantile(pooled, 0.5))} ms, "
              f"p95 {ms(quantile(pooled, 0.95))} ms.", ""]
    with open(out, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", action="append", required=True, help="bench_mbm --json output")
    p.add_argument("--out", required=True, help="the output folder (must exist)")
    p.add_argument("--prefix", default="mbm")
    p.add_argument("--markdown", help="also write the tables of docs/mbm.md to this file")
    a = p.parse_args()
    if not os.path.isdir(a.out):
        sys.exit(f"mbm_plots.py: {a.out}: --out: the folder does not exist")
    runs, budget = read(a.json)
    solved_vs_time(runs, budget, os.path.join(a.out, f"{a.prefix}_solved_vs_time.png"))
    checks(runs, os.path.join(a.out, f"{a.prefix}_checks.png"))
    if a.markdown:
        markdown(runs, a.markdown)


if __name__ == "__main__":
    main()
