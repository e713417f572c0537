#!/usr/bin/env python3
"""The paper's Figure 2 and its t-tests, from `neatm run` results folders.

    python3 analysis/figure2.py RESULTS... [--out DIR]

RESULTS are folders of gathering experiments (one per environment, e.g. from
specs/table2_env1.spec). Writes DIR/figure2.png and .svg: box plots, per environment and
method, of each run's average team fitness (the mean fitness of its last generation) and of
its maximum (the best team's fitness), both normalised to [0, 1] as in equation (2). Prints,
and writes to DIR/table.md, a two-tailed t-test per environment on both, and our task
performance beside the paper's.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from results import METHOD_NAMES, PAPER, load  # noqa: E402

ORDER = ["neatm", "neat"]
COLORS = {"neatm": "#1f77b4", "neat": "#ff7f0e"}


def per_run(exp, method):
    runs = exp.runs(method)
    return (np.array([r["final_mean_fitness"] for r in runs]),
            np.array([r["best_fitness"] for r in runs]))


def t_test(a, b):
    """Two-tailed Student's t-test (Numerical Recipes' ttest, the paper's [13])."""
    if len(a) < 2 or len(b) < 2:
        return float("nan"), float("nan")
    t, p = stats.ttest_ind(a, b, equal_var=True)
    return float(t), float(p)


def plot(experiments, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, which, title in [(axes[0], 0, "Average team fitness"),
                             (axes[1], 1, "Maximum team fitness")]:
        data, positions, colors, ticks, labels = [], [], [], [], []
        for i, exp in enumerate(experiments):
            methods = [m for m in ORDER if m in exp.methods]
            for j, m in enumerate(methods):
                data.append(per_run(exp, m)[which])
                positions.append(3 * i + j)
                colors.append(COLORS[m])
            ticks.append(3 * i + (len(methods) - 1) / 2)
            labels.append(exp.label)
        boxes = ax.boxplot(data, positions=positions, widths=0.8, patch_artist=True)
        for patch, c in zip(boxes["boxes"], colors):
            patch.set_facecolor(c)
            patch.set_alpha(0.6)
        ax.set_xticks(ticks)
        ax.set_xticklabels(labels)
        ax.set_ylabel("fitness (normalised, equation 2)")
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLORS[m], alpha=0.6) for m in ORDER]
    axes[1].legend(handles, [METHOD_NAMES[m] for m in ORDER], loc="lower right")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"figure2.{ext}"), dpi=120)
    plt.close(fig)


def champion_of(exp, method):
    """The run with the best team, and its record."""
    runs = exp.runs(method)
    return max(runs, key=lambda r: r["best_fitness"]) if runs else None


def table(experiments):
    lines = ["| environment | method | runs | mean best task performance | max (ours) "
             "| max (paper) | generation of the best (ours / paper) | champion sensors "
             "IR + US | champion hidden nodes |",
             "|---|---|---|---|---|---|---|---|---|"]
    for exp in experiments:
        for m in [m for m in ORDER if m in exp.methods]:
            runs = exp.runs(m)
            perf = np.array([r["best_task_performance"] for r in runs])
            best = champion_of(exp, m)
            paper = PAPER.get(exp.environment, {}).get(m)
            sensors = best.get("champion", {}).get("sensors", []) if best else []
            ir = sum(s["type"] == "ir" for s in sensors)
            hidden = best.get("champion", {}).get("hidden_nodes", "?") if best else "?"
            lines.append(
                f"| {exp.label} | {METHOD_NAMES[m]} | {len(runs)} | {perf.mean():.1f}% "
                f"| {perf.max():.1f}% | {str(paper[0]) + '%' if paper else 'n/a'} "
                f"| {best['best_generation'] if best else '?'} / "
                f"{paper[1] if paper else 'n/a'} | {ir} + {len(sensors) - ir} | {hidden} |")
    lines += ["", "| environment | fitness | NEAT-M mean | NEAT mean | t | p (two-tailed) "
              "| which is better (p < 0.05) |", "|---|---|---|---|---|---|---|"]
    for exp in experiments:
        if not all(m in exp.methods for m in ORDER):
            continue
        for which, name in [(0, "average"), (1, "maximum")]:
            a, b = per_run(exp, "neatm")[which], per_run(exp, "neat")[which]
            t, p = t_test(a, b)
            if p != p:  # nan: fewer than two runs a side, or no spread at all
                better = "n too small" if min(len(a), len(b)) < 2 else "no spread to test"
            elif p >= 0.05:
                better = "neither (not significant)"
            else:
                better = "NEAT-M" if a.mean() > b.mean() else "NEAT"
            lines.append(f"| {exp.label} | {name} | {a.mean():.3f} | {b.mean():.3f} "
                         f"| {t:.2f} | {p:.3g} | {better} |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results folders of gathering runs")
    parser.add_argument("--out", default=".", help="where the figure and table go")
    args = parser.parse_args(argv)
    experiments = load(args.results)
    os.makedirs(args.out, exist_ok=True)
    plot(experiments, args.out)
    text = table(experiments)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)
    print(f"wrote {os.path.join(args.out, 'figure2.png')}, .svg and table.md")


if __name__ == "__main__":
    main()
