#!/usr/bin/env python3
"""Statistics of narrowness sweeps (bench_narrowness --json; docs/narrowness.md), from the records
only, with fixed seeds:

  * success rate per problem and planner with its Wilson 95 % interval;
  * median collision checks (a failed run counts as more than any solved one) with a bootstrap
    95 % interval (2,000 resamples, seed 1);
  * paired comparisons of pca against each other planner on the same problem and seed: wins,
    losses and ties in collision checks (a failure loses to any success), and the exact
    two-sided sign test's p-value.

  narrowness_stats.py RECORDS.json [--md OUT.md] [--plots DIR]

--plots draws success and median checks against slot width, one panel per dimension (needs
matplotlib; without it, says so and draws nothing). Exit 2 on a file that is not a sweep's
records."""
import argparse
import json
import math
import random
import sys
from collections import defaultdict

Z = 1.959963984540054  # the normal quantile of 97.5 %


def wilson(k, n):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def median(xs):
    s = sorted(xs)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def bootstrap_median(xs, rng, resamples=2000):
    if not xs:
        return (math.nan, math.nan)
    ms = sorted(median([rng.choice(xs) for _ in xs]) for _ in range(resamples))
    return (ms[int(0.025 * resamples)], ms[int(0.975 * resamples) - 1])


def sign_test(wins, losses):
    n = wins + losses
    if n == 0:
        return 1.0
    k = min(wins, losses)
    p = sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n
    return min(1.0, 2 * p)


def narrow(r):
    return r.get("narrow_dims", 1)


def checks_of(r):
    return r["collision_checks"] if r["solved"] else math.inf


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if math.isinf(x):
        return "fail"
    return f"{x:,.0f}"


def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
        runs = j["runs"]
        for r in runs:
            for k in ("problem", "dim", "width", "planner", "run", "seed", "solved",
                      "collision_checks"):
                r[k]
        return j["config"], runs
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"error: {path}: not a narrowness sweep's records ({e})", file=sys.stderr)
        sys.exit(2)


def report(config, runs):
    rng = random.Random(1)
    cells = defaultdict(list)
    for r in runs:
        cells[(r["dim"], r["width"], narrow(r), r["planner"])].append(r)
    planners = list(dict.fromkeys(r["planner"] for r in runs))
    problems = sorted({(r["dim"], r["width"], narrow(r)) for r in runs},
                      key=lambda p: (p[2] != 1, p[0], -p[1]))
    out = ["| d | narrow in | width | planner | solved | 95 % interval | median checks | "
           "95 % interval |", "|---|---|---|---|---|---|---|---|"]
    summary = {}
    for d, w, m in problems:
        for p in planners:
            rs = cells.get((d, w, m, p), [])
            if not rs:
                continue
            k = sum(r["solved"] for r in rs)
            lo, hi = wilson(k, len(rs))
            xs = [checks_of(r) for r in rs]
            med = median(xs)
            blo, bhi = bootstrap_median(xs, rng)
            summary[(d, w, m, p)] = (k, len(rs), med)
            out.append(f"| {d} | {m} | {w:g} | {p} | {k}/{len(rs)} | [{lo:.2f}, {hi:.2f}] | "
                       f"{fmt(med)} | [{fmt(blo)}, {fmt(bhi)}] |")
    # Paired: pca against each other planner, same problem and seed.
    out += ["", "| d | narrow in | width | pca vs | pca better | worse | ties | sign test p |",
            "|---|---|---|---|---|---|---|---|"]
    by_key = {(r["dim"], r["width"], narrow(r), r["planner"], r["run"], r["seed"]): r
              for r in runs}
    totals = defaultdict(lambda: [0, 0, 0])
    for d, w, m in problems:
        for other in planners:
            if other == "pca":
                continue
            wins = losses = ties = 0
            for (dd, ww, mm, p, run, seed), r in by_key.items():
                if (dd, ww, mm, p) != (d, w, m, "pca"):
                    continue
                o = by_key.get((d, w, m, other, run, seed))
                if o is None:
                    continue
                a, b = checks_of(r), checks_of(o)
                if a < b:
                    wins += 1
                elif a > b:
                    losses += 1
                else:
                    ties += 1
            if wins + losses + ties == 0:
                continue
            t = totals[(other, "1" if m == 1 else "d - 1")]
            t[0] += wins
            t[1] += losses
            t[2] += ties
            out.append(f"| {d} | {m} | {w:g} | {other} | {wins} | {losses} | {ties} | "
                       f"{sign_test(wins, losses):.3g} |")
    out += ["", "| every problem narrow in | pca vs | pca better | worse | ties | sign test p |",
            "|---|---|---|---|---|---|"]
    for (other, cls), (wn, ls, ti) in sorted(totals.items(), key=lambda x: (x[0][1], x[0][0])):
        out.append(f"| {cls} | {other} | {wn} | {ls} | {ti} | {sign_test(wn, ls):.3g} |")
    head = (f"{len(runs)} runs: d in {sorted({r['dim'] for r in runs})}, widths "
            f"{sorted({r['width'] for r in runs}, reverse=True)}, planners {', '.join(planners)}; "
            f"time budget {config.get('time')} s, sample budget {config.get('max_samples')}, "
            f"resolution {config.get('resolution')}; every solved path verified: "
            f"{all(r['verified'] for r in runs if r['solved'])}")
    return head, "\n".join(out), summary, problems, planners


def plots(summary, problems, planners, folder):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plots (apt install python3-matplotlib)",
              file=sys.stderr)
        return
    import os
    os.makedirs(folder, exist_ok=True)
    dims = sorted({d for d, _, _ in problems})
    for what, idx, name in (("success rate", 0, "success"), ("median collision checks", 2, "checks")):
        fig, axes = plt.subplots(1, len(dims), figsize=(3 * len(dims), 3), squeeze=False)
        for ax, d in zip(axes[0], dims):
            widths = sorted({w for dd, w, mm in problems if dd == d and mm == d - 1})
            drawn = False
            for p in planners:
                ys = []
                for w in widths:
                    k, n, m = summary.get((d, w, d - 1, p), (0, 0, math.nan))
                    ys.append(k / n if idx == 0 and n else (m if math.isfinite(m) else math.nan))
                ax.plot(widths, ys, marker="o", label=p)
                drawn = drawn or any(y > 0 for y in ys if math.isfinite(y))
            ax.set_title(f"d = {d}, a corridor")
            ax.set_xlabel("slot width")
            ax.set_xticks(widths)
            ax.set_xticklabels([f"{w:g}" for w in widths])
            if idx == 0:
                ax.set_ylim(-0.05, 1.05)
            if idx == 2 and drawn:  # (a panel where nothing solved has no median to draw)
                ax.set_yscale("log")
        axes[0][0].set_ylabel(what)
        axes[0][-1].legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(f"{folder}/narrowness-{name}.png", dpi=120)
        print(f"wrote {folder}/narrowness-{name}.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records")
    ap.add_argument("--md")
    ap.add_argument("--plots")
    a = ap.parse_args()
    config, runs = load(a.records)
    head, table, summary, problems, planners = report(config, runs)
    text = head + "\n\n" + table + "\n"
    if a.md:
        with open(a.md, "w") as f:
            f.write(text)
    else:
        print(text)
    if a.plots:
        plots(summary, problems, planners, a.plots)
    return 0


if __name__ == "__main__":
    sys.exit(main())
