#!/usr/bin/env python3
"""Swarm scale against the paper's scale (scripts/swarm_study.sh).

    python3 analysis/swarm.py PAPER SWARM [--out DIR]

PAPER and SWARM are results folders of environment 1 and of specs/swarm.spec at one budget.
Writes DIR/swarm.png and .svg (per method, best and mean fitness over generations, median
over runs with the interquartile range shaded, for both scales) and DIR/cost.md (seconds per
generation and per robot-step, median over every generation of every run, and the task
performance of each run's best team).
"""

import argparse
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from results import METHOD_NAMES, Experiment  # noqa: E402

SCALES = [("paper", "environment 1 (20 robots)", "-"), ("swarm", "swarm (500 robots)", "--")]
COLORS = {"neatm": "#1f77b4", "neat": "#ff7f0e"}


def budget(folder):
    """Robots, population, epochs and steps from a folder's spec.resolved.yaml."""
    text = open(os.path.join(folder, "spec.resolved.yaml")).read()

    def number(section, key):
        block = re.search(rf"^{section}:\n((?:  .*\n)*)", text, re.M)
        found = re.search(rf"^  {key}: *([^\s#]+)", block.group(1), re.M) if block else None
        if not found:
            raise SystemExit(f"{folder}/spec.resolved.yaml: no {section}.{key}")
        return float(found.group(1))

    epochs = re.search(r"^epochs: *([^\s#]+)", text, re.M)
    return {"robots": number("sim", "robots"), "population": number("neat", "population"),
            "steps": number("sim", "steps"), "epochs": float(epochs.group(1))}


def series(exp, method, column):
    rows = [exp.rows(method, r["run"]) for r in exp.runs(method)]
    n = min(len(r) for r in rows)
    return np.array([[row[column] for row in r[:n]] for r in rows])


def plot(exps, out):
    methods = [m for m in ("neatm", "neat") if all(m in e.methods for e in exps)]
    fig, axes = plt.subplots(1, len(methods), figsize=(6 * len(methods), 3.8), squeeze=False)
    for ax, method in zip(axes[0], methods):
        for (key, label, style), exp in zip(SCALES, exps):
            for column, what in (("best_fitness", "best"), ("mean_fitness", "mean")):
                data = series(exp, method, column)
                x = np.arange(data.shape[1])
                q1, med, q3 = np.percentile(data, [25, 50, 75], axis=0)
                color = COLORS[method] if what == "best" else "#888888"
                ax.plot(x, med, style, color=color,
                        label=f"{label}, {what} (n = {data.shape[0]})")
                ax.fill_between(x, q1, q3, color=color, alpha=0.15)
        ax.set_title(METHOD_NAMES[method])
        ax.set_xlabel("generation")
        ax.set_ylabel("fitness (normalised)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.text(0.5, 0.005, "median over runs, interquartile range shaded", ha="center",
             fontsize=9)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"swarm.{ext}"), dpi=150)
    plt.close(fig)


def cost(exps, out):
    lines = ["| scale | method | s / generation | ns / robot-step (both threads) | "
             "best task performance per run (%) |", "|---|---|---|---|---|"]
    for (key, label, _), exp in zip(SCALES, exps):
        b = budget(exp.folder)
        steps = b["robots"] * b["population"] * b["epochs"] * b["steps"]
        for method in exp.methods:
            seconds = series(exp, method, "generation_seconds").ravel()
            best = [r["best_task_performance"] for r in exp.runs(method)]
            lines.append(f"| {label} | {METHOD_NAMES[method]} | {np.median(seconds):.1f} | "
                         f"{1e9 * np.median(seconds) / steps:.0f} | "
                         f"{', '.join(f'{s:.1f}' for s in best)} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "cost.md"), "w") as f:
        f.write(text)
    print(text, end="")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paper")
    ap.add_argument("swarm")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    exps = [Experiment(args.paper), Experiment(args.swarm)]
    plot(exps, args.out)
    cost(exps, args.out)


if __name__ == "__main__":
    main()
