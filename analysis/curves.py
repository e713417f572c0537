#!/usr/bin/env python3
"""Fitness and morphology over generations, from `neatm run` results folders.

    python3 analysis/curves.py RESULTS... [--out DIR]

Writes DIR/curves.png and .svg: per environment (a row each), the best and mean fitness over
generations (mean over runs, with the spread between runs shaded) per method, and the best
genome's sensor counts, FOV and range over generations.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from results import METHOD_NAMES, load  # noqa: E402

COLORS = {"neatm": "#1f77b4", "neat": "#ff7f0e"}


def series(exp, method, column):
    """runs x generations, cut to the shortest run."""
    rows = [exp.rows(method, r["run"]) for r in exp.runs(method)]
    if not rows:
        return None
    n = min(len(r) for r in rows)
    return np.array([[row[column] for row in r[:n]] for r in rows])


def band(ax, data, color, label, style="-"):
    x = np.arange(data.shape[1])
    mean = data.mean(axis=0)
    ax.plot(x, mean, style, color=color, label=label)
    ax.fill_between(x, data.min(axis=0), data.max(axis=0), color=color, alpha=0.15)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", default=".")
    args = parser.parse_args(argv)
    experiments = load(args.results)
    os.makedirs(args.out, exist_ok=True)
    fig, axes = plt.subplots(len(experiments), 3, figsize=(14, 3.6 * len(experiments)),
                             squeeze=False)
    for row, exp in zip(axes, experiments):
        for m in exp.methods:
            c = COLORS.get(m, "#555")
            name = METHOD_NAMES.get(m, m)
            band(row[0], series(exp, m, "best_fitness"), c, f"{name} best")
            band(row[0], series(exp, m, "mean_fitness"), c, f"{name} mean", "--")
            for col, style, what in [("best_ir_sensors", "-", "IR"),
                                     ("best_ultrasonic_sensors", "--", "ultrasonic")]:
                band(row[1], series(exp, m, col), c, f"{name} {what}", style)
            for col, style, what in [("best_ir_range", "-", "IR range"),
                                     ("best_ultrasonic_range", "--", "US range"),
                                     ("best_ir_fov", ":", "IR FOV / pi"),
                                     ("best_ultrasonic_fov", "-.", "US FOV / pi")]:
                data = series(exp, m, col)
                if "fov" in col:
                    data = data / np.pi
                band(row[2], data, c, f"{name} {what}", style)
        row[0].set_title(f"{exp.label}: fitness")
        row[1].set_title(f"{exp.label}: sensors of the best team")
        row[2].set_title(f"{exp.label}: range and FOV of the best team")
        for ax in row:
            ax.set_xlabel("generation")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(args.out, f"curves.{ext}"), dpi=110)
    plt.close(fig)
    print(f"wrote {os.path.join(args.out, 'curves.png')} and .svg")


if __name__ == "__main__":
    main()
