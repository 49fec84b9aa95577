#!/usr/bin/env python3
"""Plots of the benchmark outputs (Python 3 + matplotlib, Debian python3-matplotlib).

  plots.py --table1 table1.json --fig6 fig6.json --out docs/

writes
  table1_success.png   success rate per task and sampler (bars)
  table1_samples.png   collision-checked samples per run (box plots, log scale)
  table1_time.png      planning time per run (box plots, log scale)
  fig6_<task>.png      success rate over the k_MS x k_VS grid (heat map, as Fig. 6 of the paper)
"""
import argparse
import json
import os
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


def load(path):
    with open(path) as f:
        return json.load(f)


def table1_plots(data, out):
    cfg = data["config"]
    tasks, samplers = cfg["tasks"], cfg["samplers"]
    groups = defaultdict(list)
    for r in data["runs"]:
        groups[(r["task"], r["sampler"])].append(r)

    # Success rate bars, ours next to the paper's.
    fig, axes = plt.subplots(1, len(tasks), figsize=(5 * len(tasks), 4), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        xs = range(len(samplers))
        ours = [100.0 * sum(r["solved"] for r in groups[(task, s)]) / max(1, len(groups[(task, s)]))
                for s in samplers]
        paper = [100.0 * PAPER[(task, s)][1] if (task, s) in PAPER else 0.0 for s in samplers]
        ax.bar([x - 0.2 for x in xs], ours, 0.4, label="pcaprm (measured)")
        ax.bar([x + 0.2 for x in xs], paper, 0.4, label="paper, Table 1", alpha=0.6)
        for x, v in zip(xs, ours):
            ax.text(x - 0.2, v + 1, f"{v:.0f}", ha="center", fontsize=8)
        ax.set_xticks(list(xs))
        ax.set_xticklabels(samplers)
        ax.set_ylim(0, 110)
        ax.set_ylabel("success rate [%]")
        n = len(groups[(task, samplers[0])])
        ax.set_title(f"{task} ({n} runs, max {cfg['max_samples']} samples)")
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "table1_success.png"), dpi=110)
    plt.close(fig)

    for key, label, fname in (("samples", "collision-checked samples", "table1_samples.png"),
                              ("time_s", "planning time [s]", "table1_time.png")):
        fig, axes = plt.subplots(1, len(tasks), figsize=(5 * len(tasks), 4), squeeze=False)
        for ax, task in zip(axes[0], tasks):
            vals = [[max(r[key], 1e-6) for r in groups[(task, s)]] for s in samplers]
            ax.boxplot(vals, labels=samplers, sym="k+", whis=1.5)
            if key == "samples":
                for i, s in enumerate(samplers):
                    if (task, s) in PAPER:
                        ax.plot(i + 1, PAPER[(task, s)][0], "r*", ms=10,
                                label="paper mean" if i == 0 else None)
                ax.axhline(cfg["max_samples"], color="grey", ls=":", lw=1)
                ax.legend(fontsize=8, loc="lower right")
            ax.set_yscale("log")
            ax.set_ylabel(label)
            ax.set_title(task + (" (all runs; failures hit the budget)" if key == "samples" else
                                 " (all runs)"))
            ax.yaxis.grid(True, ls="-", color="lightgrey", alpha=0.5)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fname), dpi=110)
        plt.close(fig)


def fig6_plots(data, out):
    cfg = data["config"]
    grid = cfg["grid"]
    cells = defaultdict(lambda: [0, 0])
    for r in data["runs"]:
        c = cells[(r["task"], r["k_ms"], r["k_vs"])]
        c[0] += 1 if r["solved"] else 0
        c[1] += 1
    for task in cfg["tasks"]:
        m = [[(100.0 * cells[(task, km, kv)][0] / cells[(task, km, kv)][1])
              if cells[(task, km, kv)][1] else float("nan") for kv in grid] for km in grid]
        budget = cfg["max_samples_yellow_can"] if task == "yellow-can" else cfg[
            "max_samples_t_object"]
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        im = ax.imshow(m, origin="lower", cmap="viridis", vmin=0, vmax=100, aspect="auto")
        ax.set_xticks(range(len(grid)))
        ax.set_xticklabels(grid)
        ax.set_yticks(range(len(grid)))
        ax.set_yticklabels(grid)
        ax.set_xlabel("k_VS")
        ax.set_ylabel("k_MS")
        if len(grid) <= 10:
            for i in range(len(grid)):
                for j in range(len(grid)):
                    v = m[i][j]
                    ax.text(j, i, f"{v:.0f}", ha="center", va="center",
                            color="white" if v < 60 else "black", fontsize=8)
        ax.set_title(f"{task}: success [%], {cfg['runs']} runs/cell, max {budget} samples")
        fig.colorbar(im, ax=ax, label="success rate [%]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"fig6_{task}.png"), dpi=110)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--table1", help="JSON output of bench_table1")
    ap.add_argument("--fig6", help="JSON output of bench_fig6")
    ap.add_argument("--out", default=".", help="output directory")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.table1:
        table1_plots(load(a.table1), a.out)
    if a.fig6:
        fig6_plots(load(a.fig6), a.out)
    if not (a.table1 or a.fig6):
        ap.error("give --table1 and/or --fig6")


if __name__ == "__main__":
    main()
