"""The report of results folders of a task other than gathering (a built-in one such as xor, or
a plugin's): the paper's Figure 2 and its tests are of the gathering task, so this report has
what any task's runs have: per method the runs, how many solved it, their best and final mean
fitness and the task performance (table.md), the learning curves of best and mean fitness
(curves.png / .svg / .pdf), and every generation in long format (generations.csv).
report.py calls write() for such folders."""

import os

import numpy as np

from plotting import COLORS, plt, save_figure
from results import METHOD_NAMES

CURVES_CAPTION = ("Learning curves: per folder and method, the best and the mean fitness of "
                  "each generation, averaged over the runs that reached it (lines), and each "
                  "run's best (thin).")
TABLE_CAPTION = ("Per folder and method (summary.json): the runs, those that solved the task, "
                 "the mean and the largest of the runs' best fitness, the mean over runs of "
                 "their last generation's mean fitness, the mean best task performance (the "
                 "task's score), and the generations run.")


def fmt(value):
    return "?" if value is None else f"{value:.4g}"


def table(experiments):
    lines = ["| folder | method | runs | solved | mean best fitness | max best fitness "
             "| mean final mean fitness | mean best task performance "
             "| mean generations to solve |",
             "|---|---|---|---|---|---|---|---|---|"]
    for exp in experiments:
        for m in exp.methods:
            s = exp.summary["methods"][m]
            lines.append(f"| `{exp.folder}` | {m} | {s.get('runs', 0)} | {s.get('solved_runs', 0)} "
                         f"| {fmt(s.get('mean_best_fitness'))} | {fmt(s.get('max_best_fitness'))} "
                         f"| {fmt(s.get('mean_final_mean_fitness'))} "
                         f"| {fmt(s.get('mean_best_task_performance'))} "
                         f"| {fmt(s.get('mean_generations')) if s.get('solved_runs') else 'none solved'} |")
    return "\n".join(lines) + "\n"


def mean_by_generation(series):
    """The mean at each generation over the series that reach it (runs may end early)."""
    longest = max(len(s) for s in series)
    return [float(np.mean([s[g] for s in series if g < len(s)])) for g in range(longest)]


def curves(experiments):
    fig, axes = plt.subplots(len(experiments), 2, figsize=(10, 3.2 * len(experiments)),
                             squeeze=False)
    for row, exp in zip(axes, experiments):
        for ax, column, title in ((row[0], "best_fitness", "best fitness"),
                                  (row[1], "mean_fitness", "mean fitness")):
            for m in exp.methods:
                runs = [[r[column] for r in exp.rows(m, rec["run"])] for rec in exp.runs(m)]
                if not runs:
                    continue
                color = COLORS.get(m)
                for values in runs:
                    ax.plot(values, color=color, alpha=0.25, linewidth=0.8)
                ax.plot(mean_by_generation(runs), color=color, linewidth=2,
                        label=METHOD_NAMES.get(m, m))
            ax.set_title(f"{exp.label}: {title}", fontsize=10)
            ax.set_xlabel("generation")
            ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def describe(exp):
    counts = ", ".join(f"{len(exp.runs(m))} run(s) of {METHOD_NAMES.get(m, m)}"
                       for m in exp.methods)
    # The spec's generations are the summary's for gathering alone; every record has its own.
    ran = sorted({r["generations"] for r in exp.summary.get("records", []) if "generations" in r})
    generations = exp.summary.get("generations") or (
        "?" if not ran else str(ran[0]) if len(ran) == 1 else f"{ran[0]} to {ran[-1]}")
    return (f"`{exp.folder}`: task {exp.task}; {counts}; {generations} generations. Made by: "
            f"{exp.provenance()}")


def sections(experiments, table_md, time_line):
    return [
        ("h1", "neatm report"),
        ("p", time_line),
        ("p", "Results folders (of tasks other than gathering: no Figure 2, which is the "
              "gathering task's):"),
        ("ul", [describe(e) for e in experiments]),
        ("h2", "Runs per method"),
        ("p", TABLE_CAPTION),
        ("table", table_md),
        ("h2", "Learning curves"),
        ("img", ("curves.png", "Best and mean fitness over generations")),
        ("p", CURVES_CAPTION + " Also curves.svg and curves.pdf."),
        ("h2", "Data"),
        ("p", "generations.csv: every generation of every run in long format (folder, method, "
              "run, then generations.csv's columns and best_so_far_fitness)."),
    ]


def write(experiments, out):
    """curves.*, and the table; returns the table's Markdown."""
    os.makedirs(out, exist_ok=True)
    save_figure(curves(experiments), out, "curves")
    return table(experiments)
