#!/usr/bin/env python3
"""The sensitivity study's table and figure, from scripts/sensitivity.sh's folders.

    python3 analysis/sensitivity.py RUNS [--out DIR]

RUNS holds one folder per setting (default, vector, ...), each with env1, env2, env3 results
folders. Writes DIR/table.md and DIR/sensitivity.png / .svg: per setting and environment, each
method's mean and best task performance over its runs (each run's best team), the NEAT-M minus
NEAT difference of the runs' best task performance with a two-tailed Student's t-test, and both
methods' generation-0 best and mean fitness (normalised, as in equation (2)).
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results import METHOD_NAMES, Experiment  # noqa: E402

SETTINGS = [  # folder, what it changes from the default
    ("default", "base: two wheels, d_max 0.013"),
    ("vector", "sim.motion: vector"),
    ("max_step_0.0013", "sim.max_step: 0.0013"),
    ("wait_500", "sim.wait_for_help: 500"),
    ("robots_in_zone", "sim.robots_in_zone: true"),
]
METHODS = ["neatm", "neat"]
COLORS = {"neatm": "#1f77b4", "neat": "#d62728"}


def t_test(a, b):
    """Two-tailed Student's t-test; None when either side has fewer than two runs."""
    if len(a) < 2 or len(b) < 2 or (np.var(a) == 0 and np.var(b) == 0):
        return None, None
    t, p = stats.ttest_ind(a, b, equal_var=True)
    return float(t), float(p)


def cell(exp, method):
    runs = exp.runs(method)
    best = np.array([r["best_task_performance"] for r in runs], dtype=float)
    first = [exp.rows(method, r["run"])[0] for r in runs]
    return {
        "n": len(runs),
        "best": best,
        "gen0_best": float(np.mean([row["best_fitness"] for row in first])),
        "gen0_mean": float(np.mean([row["mean_fitness"] for row in first])),
    }


def collect(root):
    table = []
    for name, what in SETTINGS:
        for env in (1, 2, 3):
            folder = os.path.join(root, name, f"env{env}")
            if not os.path.exists(os.path.join(folder, "summary.json")) or \
                    os.path.exists(os.path.join(folder, ".running")):
                continue
            exp = Experiment(folder)
            cells = {m: cell(exp, m) for m in METHODS if m in exp.methods}
            if len(cells) < 2:
                continue
            t, p = t_test(cells["neatm"]["best"], cells["neat"]["best"])
            table.append({"setting": name, "what": what, "env": env, "cells": cells,
                          "t": t, "p": p,
                          "diff": float(cells["neatm"]["best"].mean() - cells["neat"]["best"].mean())})
    return table


def verdict(row):
    if row["p"] is None:
        return "n too small"
    if row["p"] >= 0.05:
        return "no significant difference"
    return ("NEAT-M" if row["diff"] > 0 else "NEAT") + " better (p < 0.05)"


def write_table(table, path):
    lines = ["| setting | env | runs | NEAT-M mean / best | NEAT mean / best | NEAT-M - NEAT | t | p | "
             "which is better | gen-0 best (M / N) | gen-0 mean (M / N) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in table:
        m, n = row["cells"]["neatm"], row["cells"]["neat"]
        t = "-" if row["t"] is None else f"{row['t']:.2f}"
        p = "-" if row["p"] is None else f"{row['p']:.3g}"
        lines.append(
            f"| {row['what']} | {row['env']} | {m['n']} / {n['n']} | "
            f"{m['best'].mean():.1f}% / {m['best'].max():.1f}% | "
            f"{n['best'].mean():.1f}% / {n['best'].max():.1f}% | {row['diff']:+.1f} | {t} | {p} | "
            f"{verdict(row)} | {m['gen0_best']:.3f} / {n['gen0_best']:.3f} | "
            f"{m['gen0_mean']:.3f} / {n['gen0_mean']:.3f} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def plot(table, out):
    settings = [s for s, _ in SETTINGS if any(r["setting"] == s for r in table)]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    for ax, env in zip(axes, (1, 2, 3)):
        for i, s in enumerate(settings):
            row = next((r for r in table if r["setting"] == s and r["env"] == env), None)
            if row is None:
                continue
            for j, method in enumerate(METHODS):
                best = row["cells"][method]["best"]
                x = i + (j - 0.5) * 0.35
                ax.bar(x, best.mean(), width=0.33, color=COLORS[method], alpha=0.35)
                ax.plot(np.full(len(best), x), best, "o", color=COLORS[method], ms=4)
            if row["p"] is not None:
                ax.text(i, 102, f"p={row['p']:.2g}", ha="center", fontsize=7)
        ax.set_xticks(range(len(settings)))
        ax.set_xticklabels(settings, rotation=30, ha="right", fontsize=8)
        ax.set_title(f"environment {env}")
        ax.set_ylim(0, 110)
    axes[0].set_ylabel("best task performance of each run (%)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLORS[m], alpha=0.6) for m in METHODS]
    fig.legend(handles, [METHOD_NAMES[m] for m in METHODS], loc="upper right")
    fig.suptitle("One setting changed at a time: bars are means over runs, points are runs")
    fig.tight_layout(rect=(0, 0, 0.93, 0.95))
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"sensitivity.{ext}"), dpi=150)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()
    table = collect(args.runs)
    if not table:
        raise SystemExit(f"{args.runs}: no finished settings")
    os.makedirs(args.out, exist_ok=True)
    write_table(table, os.path.join(args.out, "table.md"))
    plot(table, args.out)


if __name__ == "__main__":
    main()
