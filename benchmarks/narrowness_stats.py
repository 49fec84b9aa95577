#!/usr/bin/env python3
"""Statistics of narrowness sweeps (bench_narrowness --json; docs/narrowness.md), from the records
only, with fixed seeds:

  * success rate per problem and planner with its Wilson 95 % interval;
  * median collision checks (a failed run counts as more than any solved one) with a bootstrap
    95 % interval (2,000 resamples, seed 1);
  * paired comparisons of pca against each other planner on the same problem and seed: wins,
    losses and ties in collision checks (a failure loses to any success), and the exact
    two-sided sign test's p-value.

  narrowness_stats.py RECORDS.json[.gz] [--md OUT.md] [--plots DIR]

The records are bench_narrowness's (the synthetic slots: by dimension, width and narrow
directions) or bench_mbm --clearances' (MotionBenchMaker problems narrowed to goal clearances:
by class and clearance; a level a problem cannot take, above its goal's clearance or with its
start then in collision, is dropped and counted, not a failure). For the latter, also the
hypothesis of issue 29 per class at clearances <= 2 mm: pca "pays" against a baseline when it
solves more runs, or as many with more paired wins than losses in collision checks; and the
crossover, the largest clearance from which down pca pays against every pcaprm baseline.

--plots draws success and median checks against slot width (one panel per dimension) or against
clearance (one panel per class) (needs matplotlib; without it, says so and draws nothing). The
outputs are written atomically (a temporary file renamed); an output that exists and is not a
regular file (a FIFO, a device), or that names the records, is refused. Exit 2 on a file that is
not a sweep's records or a refused output."""
import argparse
import json
import math
import os
import random
import stat
import sys
import tempfile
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
        if path.endswith(".gz"):
            import gzip
            with gzip.open(path, "rt") as f:
                j = json.load(f)
        else:
            with open(path) as f:
                j = json.load(f)
        runs = j["runs"]
        mbm = j["config"].get("experiment") == "mbm"
        keys = ("class", "clearance_mm", "status", "reason") if mbm else ("dim", "width")
        for r in runs:
            for k in ("problem", "planner", "run", "seed", "solved", "collision_checks") + keys:
                r[k]
        if mbm and not j["config"].get("clearances_mm"):
            raise ValueError("bench_mbm records without --clearances")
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
    plt = pyplot()
    if plt is None:
        return []
    written = []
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
            axes_of(ax, widths, f"d = {d}, a corridor", "slot width", idx == 0, drawn)
        written.append(figure_of(fig, axes, what, f"{folder}/narrowness-{name}.png"))
    return written


def axes_of(ax, xs, title, xlabel, rate, drawn, size=None):
    """A panel's x ticks at the levels, its title and labels; a rate's y in [0, 1], checks on a
    log axis (not where nothing solved: a panel with no median to draw)."""
    ax.set_xticks(xs)
    ax.set_xticklabels([f"{x:g}" for x in xs], fontsize=size)
    ax.set_title(title, fontsize=size and size + 2)
    ax.set_xlabel(xlabel, fontsize=size and size + 1)
    if rate:
        ax.set_ylim(-0.05, 1.05)
    elif drawn:
        ax.set_yscale("log")


def figure_of(fig, axes, what, path):
    axes[0][0].set_ylabel(what)
    axes[0][-1].legend(fontsize=5)
    fig.tight_layout()
    return (path, fig)


BASELINES = ("growth-region", "gaussian", "bridge")


def strategy(planner):
    """pca-joint -> pca; growth-region-joint -> growth-region; ompl-prm -> ompl-prm."""
    if planner.startswith("ompl-"):
        return planner
    for s in ("growth-region", "gaussian", "bridge", "pca"):
        if planner.startswith(s + "-") or planner == s:
            return s
    return planner


def mbm_report(config, runs):
    rng = random.Random(1)
    levels = sorted({r["clearance_mm"] for r in runs}, reverse=True)
    classes = sorted({r["class"].split("@")[0] for r in runs})
    planners = list(dict.fromkeys(r["planner"] for r in runs))
    pca = next((p for p in planners if strategy(p) == "pca"), None)
    cls = lambda r: r["class"].split("@")[0]
    kept = [r for r in runs if r["status"] != "refused"]
    dropped = defaultdict(set)
    for r in runs:
        if r["status"] == "refused":
            dropped[(cls(r), r["clearance_mm"])].add(r["problem"])
    cells = defaultdict(list)
    for r in kept:
        cells[(cls(r), r["clearance_mm"], r["planner"])].append(r)
    by_key = {(cls(r), r["clearance_mm"], r["problem"], r["run"], r["planner"]): r for r in kept}

    def time_of(r):
        return r["time_s"] if r["solved"] else math.inf

    def paired(c, levels_, other):
        wins = losses = ties = 0
        for (cc, lv, prob, run, p), r in by_key.items():
            if cc != c or lv not in levels_ or p != pca:
                continue
            o = by_key.get((cc, lv, prob, run, other))
            if o is None:
                continue
            a, b = checks_of(r), checks_of(o)
            wins, losses, ties = (wins + (a < b), losses + (a > b), ties + (a == b))
        return wins, losses, ties

    def solved(c, levels_, p):
        rs = [r for lv in levels_ for r in cells.get((c, lv, p), [])]
        return sum(r["solved"] for r in rs), len(rs)

    def pays(c, levels_, other):
        (k, n), (ko, no) = solved(c, levels_, pca), solved(c, levels_, other)
        w, l, _ = paired(c, levels_, other)
        return n > 0 and no > 0 and (k > ko or (k == ko and w > l))

    out = ["| class | clearance (mm) | problems (dropped) | planner | solved | 95 % interval | "
           "median time (ms) | 95 % interval | median checks | 95 % interval |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    summary = {}
    for c in classes:
        for lv in levels:
            probs = {r["problem"] for r in runs if cls(r) == c and r["clearance_mm"] == lv}
            d = len(dropped[(c, lv)])
            for p in planners:
                rs = cells.get((c, lv, p), [])
                if not rs:
                    if p == planners[0]:
                        out.append(f"| {c} | {lv:g} | {len(probs) - d} ({d}) | all | - | | | | | |")
                    continue
                k = sum(r["solved"] for r in rs)
                lo, hi = wilson(k, len(rs))
                ts = [time_of(r) * 1e3 for r in rs]
                xs = [checks_of(r) for r in rs]
                tm, (tlo, thi) = median(ts), bootstrap_median(ts, rng)
                cm, (clo, chi) = median(xs), bootstrap_median(xs, rng)
                summary[(c, lv, p)] = (k, len(rs), cm, tm)
                ms = lambda x: "fail" if math.isinf(x) else f"{x:.1f}"
                out.append(f"| {c} | {lv:g} | {len(probs) - d} ({d}) | {p} | {k}/{len(rs)} | "
                           f"[{lo:.2f}, {hi:.2f}] | {ms(tm)} | [{ms(tlo)}, {ms(thi)}] | {fmt(cm)} | "
                           f"[{fmt(clo)}, {fmt(chi)}] |")
    # Paired: pca against every other planner, same problem, level and run (the same seed).
    out += ["", "| class | clearance (mm) | pca vs | pca better | worse | ties | sign test p |",
            "|---|---|---|---|---|---|---|"]
    for c in classes:
        for lv in levels:
            for other in planners:
                if other == pca:
                    continue
                w, l, t = paired(c, [lv], other)
                if w + l + t:
                    out.append(f"| {c} | {lv:g} | {other} | {w} | {l} | {t} | "
                               f"{sign_test(w, l):.3g} |")
    # The hypothesis at <= 2 mm, and the crossover.
    narrow_levels = [lv for lv in levels if lv <= 2.0]
    base = [p for p in planners if strategy(p) in BASELINES]
    out += ["", "Hypothesis (issue 29), clearances <= 2 mm pooled: pca pays against a baseline "
            "when it solves more runs, or as many with more paired wins than losses in collision "
            "checks.", "",
            "| class | " + " | ".join(f"pca vs {b}: solved, wins-losses (p)" for b in base) +
            " | pays against all | crossover (mm) |",
            "|---|" + "---|" * len(base) + "---|---|"]
    held = 0
    for c in classes:
        row, all_pay = [], bool(narrow_levels) and bool(base)
        for b in base:
            (k, n), (ko, no) = solved(c, narrow_levels, pca), solved(c, narrow_levels, b)
            w, l, _ = paired(c, narrow_levels, b)
            ok = pays(c, narrow_levels, b)
            all_pay = all_pay and ok
            row.append(f"{k}/{n} vs {ko}/{no}, {w}-{l} ({sign_test(w, l):.2g}){' **yes**' if ok else ''}")
        held += all_pay
        # The crossover: the largest level L such that pca pays against every baseline at every
        # level <= L that has runs.
        cross = None
        for lv in sorted(levels):
            if any(cells.get((c, lv, p)) for p in planners):
                if all(pays(c, [lv], b) for b in base):
                    cross = lv
                else:
                    break
        out.append(f"| {c} | " + " | ".join(row) + f" | {'yes' if all_pay else 'no'} | "
                   f"{'-' if cross is None else f'{cross:g}'} |")
    out.append(f"\nThe hypothesis holds on {held} of {len(classes)} classes (it asks for 5 of 7).")
    ndrop = sum(len(v) for v in dropped.values())
    head = (f"{len(runs)} runs ({len(runs) - len(kept)} refused: {ndrop} problem-levels dropped), "
            f"{len(classes)} classes, {len({r['problem'] for r in runs})} problems, clearances "
            f"{', '.join(f'{lv:g}' for lv in levels)} mm, planners {', '.join(planners)}; "
            f"{config.get('runs')} runs each, time budget {config.get('time')} s, resolution "
            f"{config.get('resolution')} rad; every solved path verified "
            f"({config.get('verification')}): {all(r['verified'] for r in kept if r['solved'])}")
    return head, "\n".join(out), summary, classes, levels, planners


def mbm_plots(summary, classes, levels, planners, folder):
    plt = pyplot()
    if plt is None:
        return []
    written = []
    for idx, name, what in ((0, "success", "success rate"), (2, "checks", "median collision checks")):
        fig, axes = plt.subplots(1, len(classes), figsize=(2.6 * len(classes), 3), squeeze=False)
        for ax, c in zip(axes[0], classes):
            drawn = False
            for p in planners:
                ys = []
                for lv in levels:
                    k, n, m, _ = summary.get((c, lv, p), (0, 0, math.nan, math.nan))
                    ys.append((k / n if n else math.nan) if idx == 0 else (m if math.isfinite(m) else math.nan))
                ax.plot(levels, ys, marker="o", label=p, linestyle="--" if p.startswith("ompl-") else "-")
                drawn = drawn or any(math.isfinite(y) and y > 0 for y in ys)
            ax.set_xscale("log")
            ax.invert_xaxis()
            axes_of(ax, levels, c, "goal clearance (mm)", idx == 0, drawn, size=6)
        written.append(figure_of(fig, axes, what, f"{folder}/narrowness-mbm-{name}.png"))
    return written


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print("matplotlib is not installed: no plots (apt install python3-matplotlib)",
              file=sys.stderr)
        return None


def check_output(path, records):
    """An output must be a regular file or a new name in an existing folder, and not the input."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):
        kind = "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a device" if (
            stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)) else "a folder" if stat.S_ISDIR(
            st.st_mode) else "not a regular file"
        fail(f"{path}: {kind}: refusing to write")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        fail(f"{path}: folder {folder} does not exist")
    if os.path.exists(path) and os.path.samefile(path, records):
        fail(f"{path} names the records {records}: refusing to overwrite them")


def fail(msg):
    print(f"error: {msg}", file=sys.stderr)
    sys.exit(2)


def write_atomically(path, write):
    """write(file object) into a temporary file of path's folder, then renamed over path."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would make a private file
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records")
    ap.add_argument("--md")
    ap.add_argument("--plots")
    a = ap.parse_args()
    config, runs = load(a.records)
    mbm = config.get("experiment") == "mbm"
    if a.md:
        check_output(a.md, a.records)
    if a.plots:
        if not os.path.isdir(a.plots):
            fail(f"--plots {a.plots}: not a folder")
    if mbm:
        head, table, summary, classes, levels, planners = mbm_report(config, runs)
    else:
        head, table, summary, problems, planners = report(config, runs)
    text = head + "\n\n" + table + "\n"
    if a.md:
        write_atomically(a.md, lambda f: f.write(text.encode()))
    else:
        print(text)
    if a.plots:
        figs = mbm_plots(summary, classes, levels, planners, a.plots) if mbm else plots(
            summary, problems, planners, a.plots)
        for path, fig in figs:
            check_output(path, a.records)
            write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=120))
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
