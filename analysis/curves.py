#!/usr/bin/env python3
"""Fitness and morphology over generations, from `neatm run` results folders.

    python3 analysis/curves.py RESULTS... [--out DIR]

Writes DIR/curves.png (300 dpi), .svg and .pdf: per environment a 2 x 2 block: the
best-so-far and the mean fitness per method; the sensor counts, range and FOV per sensor type
(a colour each) of NEAT-M's best team so far, beside its population's mean sensor counts, and
NEAT's fixed body as reference lines. Each line is the median over runs, its band the
interquartile range (25th to 75th percentile).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from plotting import COLORS, ORDER, plt, save_figure  # noqa: E402
from results import METHOD_NAMES, ResultsError, load, sensor_types  # noqa: E402

CAPTION = ("Lines: median over runs; bands: interquartile range (25th to 75th percentile). "
           "Fitness normalised as in equation (2). Body panels: NEAT-M's best team so far (the "
           "team that set the run's best-so-far fitness, solid) and its population's mean "
           "sensor counts (dotted), a colour a sensor type; NEAT's fixed body dash-dotted. "
           "FOV in units of pi.")
# The sensor types come from the results' columns (results.sensor_types); these name and
# colour them, a type not listed by its own name and the next spare colour.
SENSOR_NAMES = {"ir": "IR", "ultrasonic": "ultrasonic"}
# A colour a sensor type, none of them a method's colour: the body panels speak of types.
SENSOR_COLORS = {"ir": "#d62728", "ultrasonic": "#2ca02c"}
SPARE_COLORS = ["#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]


def types_of(exp):
    """The sensor types of an experiment's generations.csv, in their column order."""
    for m in ORDER:
        for r in exp.runs(m):
            rows = exp.rows(m, r["run"])
            if rows:
                return sensor_types(rows[0])
    return []


def type_color(kind):
    if kind not in SENSOR_COLORS:
        SENSOR_COLORS[kind] = SPARE_COLORS[(len(SENSOR_COLORS) - 2) % len(SPARE_COLORS)]
    return SENSOR_COLORS[kind]
BEST, MEAN, FIXED = "-", ":", "-."
PANELS = [  # title, y label (range's is set from the arena)
    ("fitness", "fitness (normalised)"),
    ("sensors", "sensors"),
    ("sensor range", "range"),
    ("sensor FOV", "FOV / pi"),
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


def best_team_so_far(exp, method, column):
    """runs x generations: COLUMN of the team that holds each run's best-so-far fitness (the
    first generation to reach it), so that the body follows the fitness curve instead of
    jumping with every generation's best."""
    fitness = series(exp, method, "best_fitness")
    data = series(exp, method, column)
    holder = np.zeros(fitness.shape, dtype=int)
    for g in range(1, fitness.shape[1]):
        better = fitness[:, g] > fitness[np.arange(len(fitness)), holder[:, g - 1]]
        holder[:, g] = np.where(better, g, holder[:, g - 1])
    return np.take_along_axis(data, holder, axis=1)


def band(ax, data, color, style=BEST):
    """The median over runs with the interquartile band."""
    x = np.arange(data.shape[1])
    q1, median, q3 = np.percentile(data, [25, 50, 75], axis=0)
    ax.plot(x, median, style, color=color)
    ax.fill_between(x, q1, q3, color=color, alpha=0.18, linewidth=0)


def fixed_line(ax, data, color):
    """NEAT's body is the same in every generation of every run: one reference line."""
    ax.axhline(float(np.median(data)), color=color, linestyle=FIXED, linewidth=1.2)


def morphology(ax, exp, method, what, scale=1.0):
    """One body panel: per sensor type NEAT's fixed value, or NEAT-M's best team so far and,
    for the sensor counts, the population's mean (generations.csv records no mean range or
    FOV)."""
    for kind in types_of(exp):
        color = type_color(kind)
        best = series(exp, method, f"best_{kind}_{what}") * scale
        if method == "neat":
            fixed_line(ax, best, color)
            continue
        band(ax, best_team_so_far(exp, method, f"best_{kind}_{what}") * scale, color, BEST)
        if what == "sensors":
            band(ax, series(exp, method, f"mean_{kind}_sensors"), color, MEAN)


def range_label(exp):
    """Range is in the world's length unit; the arena's side says what that unit is."""
    w, h = exp.spec.get("sim.width"), exp.spec.get("sim.height")
    if w is None or h is None:
        return "range (world length units)"
    if float(w) == float(h):
        return f"range (arena side = {float(w):g})"
    return f"range (arena {float(w):g} x {float(h):g})"


def plot_env(axes, exp):
    """The four panels of one environment, axes in reading order."""
    for m in [m for m in ORDER if exp.runs(m)]:
        color = COLORS.get(m, "#555")
        band(axes[0], best_so_far(series(exp, m, "best_fitness")), color, BEST)
        band(axes[0], series(exp, m, "mean_fitness"), color, MEAN)
        morphology(axes[1], exp, m, "sensors")
        morphology(axes[2], exp, m, "range")
        morphology(axes[3], exp, m, "fov", 1 / np.pi)
    for ax, (title, ylabel) in zip(axes, PANELS):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("generation")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[1].yaxis.set_major_locator(MaxNLocator(integer=True))  # a body has whole sensors
    axes[2].set_ylabel(range_label(exp))


def legend_handles(experiments):
    line = plt.Line2D
    present = [m for m in ORDER if any(e.runs(m) for e in experiments)]
    handles = [line([], [], color=COLORS[m], linewidth=6, alpha=0.5) for m in present]
    labels = [f"{METHOD_NAMES[m]} (fitness)" for m in present]
    kinds = []
    for e in experiments:
        kinds += [k for k in types_of(e) if k not in kinds]
    handles += [line([], [], color=type_color(k), linewidth=6, alpha=0.5) for k in kinds]
    labels += [f"{SENSOR_NAMES.get(k, k)} (body)" for k in kinds]
    handles += [line([], [], color="black", linestyle=BEST),
                line([], [], color="black", linestyle=MEAN)]
    labels += ["best so far / best team so far", "population mean"]
    if "neat" in present:
        handles.append(line([], [], color="black", linestyle=FIXED))
        labels.append("NEAT's fixed body")
    return handles, labels


def figure(experiments):
    fig = plt.figure(figsize=(10, 7.2 * len(experiments) + 0.9), layout="constrained")
    # One 2 x 2 block per environment, under a heading that names it and its block mix.
    blocks = fig.subfigures(len(experiments), 1, squeeze=False)[:, 0]
    for sub, exp in zip(blocks, experiments):
        sub.suptitle(f"{exp.label}: {exp.mix} blocks", fontsize=11, fontweight="bold")
        plot_env(sub.subplots(2, 2).ravel(), exp)
    handles, labels = legend_handles(experiments)
    fig.legend(handles, labels, loc="outside upper center", ncol=4, frameon=False)
    fig.text(0.5, 0.0, CAPTION, ha="center", va="top", fontsize=9, wrap=True)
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
