#!/usr/bin/env python3
"""Heterogeneous teams: NEAT-M with 1, 2, 4... roles (scripts/roles_study.sh).

    python3 analysis/roles.py FOLDER... [--method neatm] [--out DIR]

Each FOLDER is a results folder of one spec with its own `team.roles` (read from its
spec.resolved.yaml); the runs of one method (METHOD/run-NN, default neatm) count. Writes DIR/roles.png and .svg (per generation, the median over runs
with the interquartile range shaded: the best team's fitness and its task performance) and
DIR/table.md (the last generation of each run: median, mean, and the two-tailed Welch t-test
of each condition against the first FOLDER's). Self-contained: it reads the CSV files
itself, so it does not depend on analysis/results.py.
"""

import argparse
import csv
import glob
import os
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from results import sensor_types  # noqa: E402

COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"]
MEASURES = [("best_fitness", "best team's fitness"),
            ("best_score", "best team's task performance (%)")]


def roles_of(folder):
    """team.roles of a results folder's spec.resolved.yaml (1 if it has none)."""
    section = False
    with open(os.path.join(folder, "spec.resolved.yaml")) as f:
        for line in f:
            if not line.startswith(" "):
                section = line.strip() == "team:"
            elif section and line.strip().startswith("roles:"):
                return int(line.split(":", 1)[1])
    return 1


def runs_of(folder, method):
    """Every finished run's generations.csv (those with a run.txt) as {column: array}."""
    runs = []
    for csv_path in sorted(glob.glob(os.path.join(folder, method, "run-*", "generations.csv"))):
        if not os.path.exists(os.path.join(os.path.dirname(csv_path), "run.txt")):
            continue
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
        runs.append({key: np.array([float(r[key]) for r in rows]) for key in rows[0]})
    if not runs:
        raise SystemExit(f"roles.py: no finished {method} run in {folder}")
    return runs


def per_role_sensors(run):
    """The last generation's best sensors of each role, mean over roles."""
    keys = [k for k in run if k.startswith("role") and k.endswith("_best_sensors")]
    if not keys:
        return sum(run[f"best_{t}_sensors"][-1] for t in sensor_types(run))
    return float(np.mean([run[k][-1] for k in keys]))


def plot(conditions, out):
    fig, axes = plt.subplots(1, len(MEASURES), figsize=(10, 3.8))
    for (label, runs), colour in zip(conditions, COLOURS):
        n = min(len(r["generation"]) for r in runs)
        x = runs[0]["generation"][:n]
        for ax, (key, title) in zip(axes, MEASURES):
            values = np.array([r[key][:n] for r in runs])
            q1, med, q3 = np.percentile(values, [25, 50, 75], axis=0)
            ax.plot(x, med, color=colour, label=f"{label} ({len(runs)} runs)")
            ax.fill_between(x, q1, q3, color=colour, alpha=0.2, linewidth=0)
            ax.set_title(title, fontsize=10)
            ax.set_xlabel("generation")
    axes[0].legend(fontsize=8)
    fig.suptitle("NEAT-M, environment 1: median over runs, interquartile range shaded",
                 fontsize=10)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"roles.{ext}"), dpi=120)
    plt.close(fig)


def welch(a, b):
    if len(a) < 2 or len(b) < 2 or (np.var(a) == 0 and np.var(b) == 0):
        return "n/a"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # near-equal samples: p is still shown
        return f"{stats.ttest_ind(a, b, equal_var=False).pvalue:.3g}"


def table(conditions, out):
    measures = [("best fitness", lambda r: r["best_fitness"][-1]),
                ("task performance (%)", lambda r: r["best_score"][-1]),
                ("best fitness over the run", lambda r: float(np.max(r["best_fitness"]))),
                ("sensors of each role's best (mean over roles)", per_role_sensors)]
    base_label, base_runs = conditions[0]
    lines = ["| measure (last generation) | " +
             " | ".join(f"{label} median (mean)" for label, _ in conditions) + " | " +
             " | ".join(f"p, {label} vs {base_label}" for label, _ in conditions[1:]) + " |",
             "|---|" + "---|" * (2 * len(conditions) - 1)]
    for name, f in measures:
        values = [np.array([f(r) for r in runs]) for _, runs in conditions]
        cells = [f"{np.median(v):.4g} ({np.mean(v):.4g})" for v in values]
        cells += [welch(v, values[0]) for v in values[1:]]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    evaluations = [int(runs[0]["evaluations"][-1]) for _, runs in conditions]
    seconds = [float(np.median(np.concatenate([r["generation_seconds"] for r in runs])))
               for _, runs in conditions]
    lines.append("| evaluations in a run | " + " | ".join(str(e) for e in evaluations) +
                 " |" + " |" * (len(conditions) - 1))
    lines.append("| median seconds a generation | " +
                 " | ".join(f"{s:.2f}" for s in seconds) + " |" + " |" * (len(conditions) - 1))
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--method", default="neatm")
    parser.add_argument("--out", default=".")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    conditions = []
    for folder in args.folders:
        k = roles_of(folder)
        conditions.append(("homogeneous" if k == 1 else f"{k} roles", runs_of(folder, args.method)))
    plot(conditions, args.out)
    table(conditions, args.out)
    print(os.path.join(args.out, "table.md"))


if __name__ == "__main__":
    main()
