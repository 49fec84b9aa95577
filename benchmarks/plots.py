#!/usr/bin/env python3
"""Plots of the benchmark outputs (Python 3 + matplotlib, Debian python3-matplotlib).

  plots.py --table1 table1.json --fig6 fig6.json --out docs/

writes
  table1_success.png   success per task, sampler and profile: solved, and solved and
                       collision-free under the strict re-check (bars), next to the paper's
  table1_samples.png   collision-checked samples per run (box plots, log scale)
  table1_time.png      planning time per run (box plots, log scale)
  fig6_<task>_<profile>[_free].png  success (or solved and collision-free) over the
                       k_MS x k_VS grid (heat map, as Fig. 6 of the paper)
"""
import argparse
import json
import os
import tempfile
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PAPER = {  # Table 1 of Rosell et al. 2013: mean samples, success rate, mean time [s]
    ("t-object", "pca"): (1240, 1.00, 43.1),
    ("t-object", "gaussian"): (15740, 0.76, 1558.3),
    ("t-object", "bridge"): (15586, 0.79, 1627.8),
    ("yellow-can", "pca"): (12307, 1.00, 269.9),
    ("yellow-can", "gaussian"): (20778, 0.85, 1264.0),
    ("yellow-can", "bridge"): (21595, 0.76, 1245.5),
}


def save_atomically(fig, path):
    """Write the figure to a temporary file in the target folder, then rename it over the
    target: an interrupted or failed run never leaves a half-written PNG (docs/errors.md)."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=110)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    plt.close(fig)


def load(path):
    with open(path) as f:
        return json.load(f)


def table1_plots(data, out):
    cfg = data["config"]
    tasks, samplers = cfg["tasks"], cfg["samplers"]
    profiles = cfg.get("profiles", ["strict"])
    groups = defaultdict(list)
    for r in data["runs"]:
        groups[(r.get("profile", "strict"), r["task"], r["sampler"])].append(r)

    # Success bars per sampler: each profile's "solved" (light) and "solved and collision-free
    # under the strict re-check" (dark), next to the paper's rate.
    width = 0.8 / (len(profiles) + 1)
    fig, axes = plt.subplots(1, len(tasks), figsize=(6 * len(tasks), 4.2), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        xs = list(range(len(samplers)))
        for k, prof in enumerate(profiles):
            off = -0.4 + width * (k + 0.5)
            rs = [groups[(prof, task, s)] for s in samplers]
            solved = [100.0 * sum(r["solved"] for r in g) / max(1, len(g)) for g in rs]
            free = [100.0 * sum(r.get("verified", r["solved"]) for r in g) / max(1, len(g))
                    for g in rs]
            bars = ax.bar([x + off for x in xs], solved, width, alpha=0.35, color=f"C{k}")
            ax.bar([x + off for x in xs], free, width, color=f"C{k}", label=f"{prof}")
            for b, v in zip(bars, free):
                ax.text(b.get_x() + b.get_width() / 2, v + 1, f"{v:.0f}", ha="center", fontsize=7)
        paper = [100.0 * PAPER[(task, s)][1] if (task, s) in PAPER else 0.0 for s in samplers]
        off = -0.4 + width * (len(profiles) + 0.5)
        ax.bar([x + off for x in xs], paper, width, color="grey", label="paper, Table 1")
        ax.set_xticks(xs)
        ax.set_xticklabels(samplers)
        ax.set_ylim(0, 112)
        ax.set_ylabel("success rate [%]")
        n = len(groups[(profiles[0], task, samplers[0])])
        ax.set_title(f"{task}, {n} runs: dark = solved and collision-free, light = solved",
                     fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    save_atomically(fig, os.path.join(out, "table1_success.png"))
    plt.close(fig)

    for key, label, fname in (("samples", "collision-checked samples", "table1_samples.png"),
                              ("time_s", "planning time [s]", "table1_time.png")):
        fig, axes = plt.subplots(1, len(tasks), figsize=(6 * len(tasks), 4.2), squeeze=False)
        for ax, task in zip(axes[0], tasks):
            vals, labels = [], []
            for prof in profiles:
                for s in samplers:
                    vals.append([max(r[key], 1e-6) for r in groups[(prof, task, s)]] or [1e-6])
                    labels.append(f"{s}\n{prof}")
            ax.boxplot(vals, labels=labels, sym="k+", whis=1.5)
            if key == "samples":
                for i, lab in enumerate(labels):
                    s = lab.split("\n")[0]
                    if (task, s) in PAPER:
                        ax.plot(i + 1, PAPER[(task, s)][0], "r*", ms=8,
                                label="paper mean" if i == 0 else None)
                ax.legend(fontsize=8, loc="lower right")
            ax.set_yscale("log")
            ax.set_ylabel(label)
            ax.tick_params(axis="x", labelsize=6)
            ax.set_title(task + " (all runs; failures end at the budget)", fontsize=9)
            ax.yaxis.grid(True, ls="-", color="lightgrey", alpha=0.5)
        fig.tight_layout()
        save_atomically(fig, os.path.join(out, fname))
        plt.close(fig)


def fig6_plots(data, out):
    cfg = data["config"]
    grid = cfg["grid"]
    profile = cfg.get("profile", "strict")
    cells = defaultdict(lambda: [0, 0, 0])
    for r in data["runs"]:
        c = cells[(r["task"], r["k_ms"], r["k_vs"])]
        c[0] += 1 if r["solved"] else 0
        c[1] += 1 if r.get("verified", r["solved"]) else 0
        c[2] += 1
    for task in cfg["tasks"]:
        budget = cfg["max_samples_yellow_can"] if task == "yellow-can" else cfg[
            "max_samples_t_object"]
        for which, what in ((0, "solved"), (1, "solved and collision-free")):
            m = [[(100.0 * cells[(task, km, kv)][which] / cells[(task, km, kv)][2])
                  if cells[(task, km, kv)][2] else float("nan") for kv in grid] for km in grid]
            fig, ax = plt.subplots(figsize=(5.5, 4.5))
            im = ax.imshow(m, origin="lower", cmap="viridis", vmin=0, vmax=100, aspect="auto")
            ax.set_xticks(range(len(grid)))
            ax.set_xticklabels(grid, fontsize=7)
            ax.set_yticks(range(len(grid)))
            ax.set_yticklabels(grid, fontsize=7)
            ax.set_xlabel("k_VS")
            ax.set_ylabel("k_MS")
            if len(grid) <= 10:
                for i in range(len(grid)):
                    for j in range(len(grid)):
                        v = m[i][j]
                        ax.text(j, i, f"{v:.0f}", ha="center", va="center",
                                color="white" if v < 60 else "black", fontsize=8)
            ax.set_title(f"{task}, {profile}: {what} [%]\n{cfg['runs']} runs/cell, "
                         f"max {budget} samples", fontsize=9)
            fig.colorbar(im, ax=ax, label="rate [%]")
            fig.tight_layout()
            suffix = "" if which == 0 else "_free"
            save_atomically(fig, os.path.join(out, f"fig6_{task}_{profile}{suffix}.png"))
            plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--table1", help="JSON output of bench_table1")
    ap.add_argument("--fig6", nargs="+", help="JSON outputs of bench_fig6 (one per profile)")
    ap.add_argument("--out", default=".", help="output directory")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.table1:
        table1_plots(load(a.table1), a.out)
    for f in a.fig6 or []:
        fig6_plots(load(f), a.out)
    if not (a.table1 or a.fig6):
        ap.error("give --table1 and/or --fig6")


if __name__ == "__main__":
    main()
