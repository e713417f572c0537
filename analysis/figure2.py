#!/usr/bin/env python3
"""The paper's Figure 2 and its t-tests, from `neatm run` results folders.

    python3 analysis/figure2.py RESULTS... [--out DIR]

RESULTS are folders of gathering experiments (one per environment, e.g. from
specs/table2_env1.spec). Writes DIR/figure2.png (300 dpi), .svg and .pdf: box plots, per
environment and method, of each run's average team fitness (the mean fitness of its last
generation) and of its maximum (the best team's fitness), both normalised to [0, 1] as in
equation (2); each run is a point over its box, and each environment is labelled with its block
mix, the runs per method (n) and Welch's p. Prints, and writes to DIR/table.md, our task
performance (beside the paper's for a folder at the paper's scale: any other is named "env
N's blocks" and its differences listed) and, per environment and fitness, the difference of the means
with its 95% CI, Welch's t-test and the Mann-Whitney U test (two-tailed) and their p values
after Holm's correction over the table's comparisons, saying which method is better and
whether significantly (comparisons.py).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import comparisons as st  # noqa: E402
from plotting import COLORS, ORDER, plt, save_figure  # noqa: E402
from results import METHOD_NAMES, PAPER, ResultsError, load, write_text  # noqa: E402,F401

SIGNIFICANCE = st.SIGNIFICANCE
MEASURES = [(0, "average", "Average team fitness"), (1, "maximum", "Maximum team fitness")]


def per_run(exp, method):
    runs = exp.runs(method)
    return (np.array([r["final_mean_fitness"] for r in runs]),
            np.array([r["best_fitness"] for r in runs]))


def methods_of(exp):
    """The methods of ORDER that have runs in the folder."""
    return [m for m in ORDER if exp.runs(m)]


def compare(a, b):
    """NEAT-M's runs a against NEAT's b (comparisons.compare)."""
    return st.compare(a, b)


def plot_note(a, b):
    """n and p for the top of an environment's boxes."""
    c = compare(a, b)
    n = f"n = {len(a)}, {len(b)}"
    if c["p_welch"] is None:
        return f"{n}\n{c['why']}"
    star = " *" if c["p_welch"] < SIGNIFICANCE else ""
    return f"{n}\nWelch p = {c['p_welch']:.2g}{star}"


def plot_panel(ax, experiments, which, title):
    rng = np.random.default_rng(0)  # the points' horizontal jitter, the same every time
    top = 0.0
    ticks, labels = [], []
    for i, exp in enumerate(experiments):
        methods = methods_of(exp)
        for j, m in enumerate(methods):
            values = per_run(exp, m)[which]
            x = 3 * i + j
            box = ax.boxplot([values], positions=[x], widths=0.7, patch_artist=True,
                             showfliers=False,  # every run is drawn as a point anyway
                             medianprops={"color": "black", "linewidth": 2.2},
                             whiskerprops={"color": "#333"}, capprops={"color": "#333"})
            box["boxes"][0].set_facecolor(COLORS[m])
            box["boxes"][0].set_alpha(0.45)
            ax.scatter(x + rng.uniform(-0.18, 0.18, len(values)), values, s=14,
                       color=COLORS[m], edgecolor="black", linewidth=0.5, zorder=3)
            top = max(top, float(values.max()))
        center = 3 * i + (len(methods) - 1) / 2
        ticks.append(center)
        labels.append(f"{exp.label}\n{exp.mix}")
        if len(methods) == 2:
            a, b = per_run(exp, "neatm")[which], per_run(exp, "neat")[which]
            ax.text(center, 1.0, plot_note(a, b), transform=ax.get_xaxis_transform(),
                    ha="center", va="top", fontsize=8)
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]), top=max(top, 1e-3) * 1.35)
    ax.set_xticks(ticks)
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylabel("fitness (normalised, equation 2)")
    ax.set_title(title)
    ax.grid(axis="y", alpha=0.3)


def figure(experiments):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, (which, _, title) in zip(axes, MEASURES):
        plot_panel(ax, experiments, which, title)
    # The legend names the methods the folders have: a NEAT-M-only report shows no NEAT.
    present = [m for m in ORDER if any(m in methods_of(e) for e in experiments)]
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLORS[m], alpha=0.45) for m in present]
    handles.append(plt.Line2D([], [], color="black", linewidth=2.2))
    handles.append(plt.Line2D([], [], marker="o", linestyle="", markerfacecolor="white",
                              markeredgecolor="black", markersize=4))
    fig.legend(handles, [METHOD_NAMES[m] for m in present] + ["median", "one run"],
               loc="upper center", ncol=len(handles), frameon=False)
    caption = ("n: runs per method (NEAT-M, NEAT); p: two-tailed Welch t-test, uncorrected, "
               "* p < 0.05 (table.md: Holm-corrected, with Mann-Whitney). " if len(present) == 2
               else "One method: no tests. ")
    fig.text(0.5, -0.02, caption + "Boxes: quartiles; whiskers: 1.5 IQR.", ha="center",
             fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    return fig


def plot(experiments, out):
    return save_figure(figure(experiments), out, "figure2")


def champion_of(exp, method):
    """The run with the best team, and its record."""
    runs = exp.runs(method)
    return max(runs, key=lambda r: r["best_fitness"]) if runs else None


SHORT_NAMES = {"ir": "IR", "ultrasonic": "US"}


def sensor_counts(sensors):
    """A champion's sensors by type, the paper's two always ("2 IR + 3 US"), any other type
    the body has after them ("+ 1 light")."""
    count = {}
    for s in sensors:
        count[s["type"]] = count.get(s["type"], 0) + 1
    kinds = ["ir", "ultrasonic"] + sorted(k for k in count if k not in SHORT_NAMES)
    return " + ".join(f"{count.get(k, 0)} {SHORT_NAMES.get(k, k)}" for k in kinds)


def table(experiments):
    lines = ["| environment | method | runs | mean best task performance | max (ours) "
             "| max (paper) | generation of the best (ours / paper) | champion sensors "
             "| champion hidden nodes |",
             "|---|---|---|---|---|---|---|---|---|"]
    for exp in experiments:
        for m in methods_of(exp):
            runs = exp.runs(m)
            perf = np.array([r["best_task_performance"] for r in runs])
            best = champion_of(exp, m)
            # The paper's numbers only beside runs at its scale (the notes below say why not).
            paper = PAPER.get(exp.environment, {}).get(m) if not exp.scale_differences() else None
            sensors = best.get("champion", {}).get("sensors", []) if best else []
            hidden = best.get("champion", {}).get("hidden_nodes", "?") if best else "?"
            lines.append(
                f"| {exp.label} | {METHOD_NAMES[m]} | {len(runs)} | {perf.mean():.1f}% "
                f"| {perf.max():.1f}% | {str(paper[0]) + '%' if paper else '-'} "
                f"| {best['best_generation'] if best else '?'} / "
                f"{paper[1] if paper else '-'} | {sensor_counts(sensors)} | {hidden} |")
    for exp in experiments:
        differences = exp.scale_differences()
        if differences and exp.environment in PAPER:
            lines.append(f"\n`{exp.folder}` ({exp.label}) has the paper's block mix but not its scale "
                         f"({'; '.join(differences)}): its numbers are not set beside the "
                         "paper's.")
    if not any(methods_of(exp) == ORDER for exp in experiments):
        lines += ["", "(One method only: there is nothing to compare, so no tests.)"]
        return "\n".join(lines) + "\n"
    lines += ["", "| environment | fitness | NEAT-M mean | NEAT mean | difference (95% CI) "
              "| Welch t | p Welch (Holm) | Mann-Whitney U | p MW (Holm) | higher mean "
              "| which is better (both p < 0.05 after Holm) |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for exp in experiments:
        if methods_of(exp) != ORDER:
            lines.insert(len(lines) - 2, f"`{exp.folder}` ({exp.label}) has one method only: "
                                         "it is left out of the tests.\n")
            continue
        for which, name, _ in MEASURES:
            a, b = per_run(exp, "neatm")[which], per_run(exp, "neat")[which]
            rows.append((exp, name, a, b, compare(a, b)))
    # Holm over the table: every Welch p and every Mann-Whitney p is one comparison.
    welch = st.holm([c["p_welch"] for *_, c in rows])
    mw = st.holm([c["p_mw"] for *_, c in rows])
    fmt = lambda x: "-" if x is None else f"{x:.3g}"  # noqa: E731
    for (exp, name, a, b, c), pw, pm in zip(rows, welch, mw):
        ci = "-" if c["ci"] is None else f"{c['diff']:+.3f} ({c['ci'][0]:+.3f}, {c['ci'][1]:+.3f})"
        t = "-" if c["t"] is None else f"{c['t']:.2f}"
        raw = lambda p, q: "-" if p is None else f"{p:.3g} ({q:.3g})"  # noqa: E731
        worst = None if pw is None else max(pw, pm)
        lines.append(f"| {exp.label} | {name} | {a.mean():.3f} | {b.mean():.3f} | {ci} | {t} "
                     f"| {raw(c['p_welch'], pw)} | {fmt(c['u'])} | {raw(c['p_mw'], pm)} "
                     f"| {c['higher']} | {st.verdict(c, worst) if worst is not None else c['why']} |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results folders of gathering runs")
    parser.add_argument("--out", default=".", help="where the figure and table go")
    args = parser.parse_args(argv)
    try:
        experiments = load(args.results)
        text = table(experiments)
    except ResultsError as e:
        print(f"figure2.py: {e}", file=sys.stderr)
        sys.exit(2)
    os.makedirs(args.out, exist_ok=True)
    plot(experiments, args.out)
    write_text(os.path.join(args.out, "table.md"), text)
    sys.stdout.write(text)
    print(f"wrote {os.path.join(args.out, 'figure2.png')}, .svg, .pdf and table.md")


if __name__ == "__main__":
    main()
