#!/usr/bin/env python3
"""Fitness and morphology over generations, from `neatm run` results folders.

    python3 analysis/curves.py RESULTS... [--out DIR]

Writes DIR/curves.png (300 dpi), .svg and .pdf: per environment (a row each) and method, the
best-so-far and the mean fitness, the best team's sensor counts, and its sensor range and FOV
per type, over generations. Each line is the median over runs, its band the interquartile
range (25th to 75th percentile). NEAT's body does not evolve: it is one grey reference line.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from plotting import COLORS, FIXED_BODY_COLOR, ORDER, plt, save_figure  # noqa: E402
from results import METHOD_NAMES, ResultsError, load  # noqa: E402

CAPTION = ("Lines: median over runs; bands: interquartile range (25th to 75th percentile). "
           "Fitness normalised as in equation (2); FOV in units of pi. NEAT's fixed body is the "
           "grey line.")
SENSOR_TYPES = [("ir", "IR", "-"), ("ultrasonic", "ultrasonic", "--")]
PANELS = [  # title, y label
    ("fitness", "fitness (normalised)"),
    ("sensors of the best team", "sensors"),
    ("sensor range of the best team", "range (share of arena side)"),
    ("sensor FOV of the best team", "FOV / pi"),
]


def series(exp, method, column):
    """runs x generations, cut to the shortest run."""
    rows = [exp.rows(method, r["run"]) for r in exp.runs(method)]
    if not rows:
        return None
    n = min(len(r) for r in rows)
    return np.array([[row[column] for row in r[:n]] for r in rows])


def best_so_far(data):
    return np.maximum.accumulate(data, axis=1)


def band(ax, data, color, style="-"):
    """The median over runs with the interquartile band."""
    x = np.arange(data.shape[1])
    q1, median, q3 = np.percentile(data, [25, 50, 75], axis=0)
    ax.plot(x, median, style, color=color)
    ax.fill_between(x, q1, q3, color=color, alpha=0.18, linewidth=0)


def fixed_line(ax, data, style):
    """NEAT's body is the same in every generation of every run: one grey line."""
    ax.axhline(float(np.median(data)), color=FIXED_BODY_COLOR, linestyle=style, linewidth=1.2)


def morphology(ax, exp, method, column_of, scale=1.0):
    for kind, _, style in SENSOR_TYPES:
        data = series(exp, method, column_of(kind)) * scale
        if method == "neat":
            fixed_line(ax, data, style)
        else:
            band(ax, data, COLORS.get(method, "#555"), style)


def plot_row(row, exp):
    methods = [m for m in ORDER if exp.runs(m)]
    for m in methods:
        color = COLORS.get(m, "#555")
        band(row[0], best_so_far(series(exp, m, "best_fitness")), color, "-")
        band(row[0], series(exp, m, "mean_fitness"), color, ":")
        morphology(row[1], exp, m, lambda k: f"best_{k}_sensors")
        morphology(row[2], exp, m, lambda k: f"best_{k}_range")
        morphology(row[3], exp, m, lambda k: f"best_{k}_fov", 1 / np.pi)
    for ax, (title, ylabel) in zip(row, PANELS):
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("generation")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)


def legend_handles():
    line = plt.Line2D
    handles = [line([], [], color=COLORS[m], linewidth=6, alpha=0.5) for m in ORDER]
    labels = [METHOD_NAMES[m] for m in ORDER]
    handles += [line([], [], color=FIXED_BODY_COLOR), line([], [], color="black"),
                line([], [], color="black", linestyle=":")]
    handles.append(line([], [], color="black", linestyle="--"))
    labels += ["NEAT's fixed body", "best so far (fitness), IR (body)", "mean fitness",
               "ultrasonic (body)"]
    return handles, labels


def figure(experiments):
    fig = plt.figure(figsize=(16, 3.6 * len(experiments) + 0.9), layout="constrained")
    # One row per environment, each under a heading that names it and its block mix.
    rows = fig.subfigures(len(experiments), 1, squeeze=False)[:, 0]
    for sub, exp in zip(rows, experiments):
        sub.suptitle(f"{exp.label}: {exp.mix} blocks", fontsize=10, fontweight="bold")
        plot_row(sub.subplots(1, len(PANELS)), exp)
    handles, labels = legend_handles()
    fig.legend(handles, labels, loc="outside upper center", ncol=len(handles), frameon=False)
    fig.text(0.5, 0.0, CAPTION, ha="center", va="top", fontsize=9)
    return fig


def plot(experiments, out):
    return save_figure(figure(experiments), out, "curves")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", default=".")
    args = parser.parse_args(argv)
    try:
        experiments = load(args.results)
        for exp in experiments:  # every generations.csv read before anything is written
            for m in exp.methods:
                for r in exp.runs(m):
                    exp.rows(m, r["run"])
    except ResultsError as e:
        print(f"curves.py: {e}", file=sys.stderr)
        sys.exit(2)
    os.makedirs(args.out, exist_ok=True)
    plot(experiments, args.out)
    print(f"wrote {os.path.join(args.out, 'curves.png')}, .svg and .pdf")


if __name__ == "__main__":
    main()
