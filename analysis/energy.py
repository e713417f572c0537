#!/usr/bin/env python3
"""The cost of a body: NEAT-M with the battery off against on (scripts/energy_study.sh).

    python3 analysis/energy.py OFF ON [--out DIR]

OFF and ON are results folders of the same spec, the second with `energy.*` set. Writes
DIR/energy.png and .svg (per generation, the median over runs with the interquartile range
shaded: best fitness, the best genome's cone sensors, its mean sensor range, and its body
cost) and DIR/table.md (the last generation of each run, median and the two-tailed Welch
t-test between the conditions).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from results import Experiment, sensor_types  # noqa: E402

CONDITIONS = [("off", "no battery", "#1f77b4"), ("on", "battery on", "#d62728")]


def sensors(row):
    return sum(row[f"best_{t}_sensors"] for t in sensor_types(row))


def mean_range(row):
    """The best genome's range averaged over its sensors (a type's range counts per sensor)."""
    n = sensors(row)
    if n == 0:
        return 0.0
    return sum(row[f"best_{t}_sensors"] * row[f"best_{t}_range"] for t in sensor_types(row)) / n


def battery(folder):
    """The energy section of a results folder's spec.resolved.yaml: {key: number}."""
    found, section = {}, False
    with open(os.path.join(folder, "spec.resolved.yaml")) as f:
        for line in f:
            if not line.startswith(" "):
                section = line.strip() == "energy:"
            elif section and ":" in line:
                key, value = line.split(":", 1)
                found[key.strip()] = float(value)
    return found


def priced(coefficients):
    """The best genome's body cost per step at these coefficients (docs/model.md 11), from
    its columns: so that both conditions' bodies are priced alike (OFF's own best_body_cost
    column prices them at its own coefficients, 0)."""
    c = coefficients

    def cost(row):
        total = 0.0
        for t in sensor_types(row):
            total += row[f"best_{t}_sensors"] * (c["per_sensor"] + c["per_range"] *
                                                 row[f"best_{t}_range"] +
                                                 c["per_fov"] * row[f"best_{t}_fov"])
        return total
    return cost


def measures(price):
    return [
        ("best fitness", lambda r: r["best_fitness"]),
        ("cone sensors of the best", sensors),
        ("mean range of its sensors", mean_range),
        ("its body cost per step (battery-on prices)", price),
        ("team's battery left at the end", lambda r: r["mean_energy_left"]),
    ]


def series(exp, measure):
    """runs x generations of one measure, cut to the shortest run."""
    rows = [exp.rows("neatm", r["run"]) for r in exp.runs("neatm")]
    if not rows:
        raise SystemExit(f"{exp.folder}: no finished NEAT-M runs")
    n = min(len(r) for r in rows)
    return np.array([[measure(row) for row in r[:n]] for r in rows])


def plot(exps, measures_, out):
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.6))
    for ax, (name, measure) in zip(axes, measures_[:4]):
        for (key, label, color), exp in zip(CONDITIONS, exps):
            data = series(exp, measure)
            x = np.arange(data.shape[1])
            q1, med, q3 = np.percentile(data, [25, 50, 75], axis=0)
            ax.plot(x, med, color=color, label=f"{label} (n = {data.shape[0]})")
            ax.fill_between(x, q1, q3, color=color, alpha=0.2)
        ax.set_xlabel("generation")
        ax.set_ylabel(name, fontsize=9)
        ax.grid(alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=2, frameon=False)
    fig.text(0.5, 0.005, "median over runs, interquartile range shaded", ha="center",
             fontsize=9)
    fig.tight_layout(rect=(0, 0.03, 1, 0.92))
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"energy.{ext}"), dpi=150)
    plt.close(fig)


def table(exps, measures_, out):
    lines = ["| last generation | no battery (median) | battery on (median) | t | p |",
             "|---|---|---|---|---|"]
    for name, measure in measures_:
        a, b = (series(e, measure)[:, -1] for e in exps)
        if len(a) < 2 or len(b) < 2:
            t_text, p_text = "n too small", ""
        else:
            t, p = stats.ttest_ind(a, b, equal_var=False)
            t_text, p_text = (f"{t:.2f}", f"{p:.3g}") if np.isfinite(t) else ("equal", "")
        lines.append(f"| {name} | {np.median(a):.3g} | {np.median(b):.3g} | {t_text} | "
                     f"{p_text} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(text)
    print(text, end="")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("off")
    ap.add_argument("on")
    ap.add_argument("--out", default=".")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    exps = [Experiment(args.off), Experiment(args.on)]
    coefficients = battery(args.on)
    if not coefficients.get("capacity"):
        raise SystemExit(f"{args.on}: its spec has no battery (energy.capacity is 0)")
    m = measures(priced(coefficients))
    plot(exps, m, args.out)
    table(exps, m, args.out)


if __name__ == "__main__":
    main()
