#!/usr/bin/env python3
"""The paper's comparison under two readings of its model (issue 20), from two results folders
of one environment: the paper's words (specs/table2_envN.spec) and the authors' code
(specs/original/table2_envN.spec).

    python3 analysis/profiles.py WORDS CODE [--out DIR]

Writes DIR/profiles.md: per reading and method the runs, fitness and task performance; per
reading NEAT-M against NEAT (the paper's question), and per method one reading against the
other (does the reading matter), each a family of Welch and Mann-Whitney tests, Holm-corrected
within it (comparisons.py); and the answer in words. DIR/profiles.png (300 dpi), .svg and
.pdf: box plots of each run's average and maximum team fitness, reading by reading, and the
median best-so-far fitness per method and reading.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402

import comparisons as st  # noqa: E402
from plotting import COLORS, ORDER, plt, save_figure  # noqa: E402
from results import METHOD_NAMES, ResultsError, Experiment, write_text  # noqa: E402

READINGS = [("words", "the paper's words"), ("code", "the authors' code")]
STYLES = {"words": "-", "code": "--"}
MEASURES = [("average", "final_mean_fitness"), ("maximum", "best_fitness")]
WHICH = {"the code": "the authors' code", "the words": "the paper's words"}


def values(exp, method, key):
    return np.array([r[key] for r in exp.runs(method)], float)


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}g}"


def summary_table(exps):
    lines = ["| reading | method | runs | mean of the runs' average fitness | mean best fitness "
             "| max best fitness | mean best task performance | mean evaluations |",
             "|---|---|---|---|---|---|---|---|"]
    for key, name in READINGS:
        exp = exps[key]
        for m in ORDER:
            runs = exp.runs(m)
            if not runs:
                lines.append(f"| {name} | {METHOD_NAMES[m]} | 0 | - | - | - | - | - |")
                continue
            best = values(exp, m, "best_fitness")
            lines.append(
                f"| {name} | {METHOD_NAMES[m]} | {len(runs)} "
                f"| {values(exp, m, 'final_mean_fitness').mean():.3f} | {best.mean():.3f} "
                f"| {best.max():.3f} | {values(exp, m, 'best_task_performance').mean():.1f}% "
                f"| {values(exp, m, 'evaluations').mean():.0f} |")
    return lines


def family(rows):
    """Holm over one family's Welch p values and, apart, its Mann-Whitney p values; each row
    gets its verdict from the larger adjusted p."""
    welch = st.holm([c["p_welch"] for *_, c in rows])
    mw = st.holm([c["p_mw"] for *_, c in rows])
    out = []
    for (label, measure, a, b, c), pw, pm in zip(rows, welch, mw):
        worst = None if pw is None else max(pw, pm)
        out.append((label, measure, a, b, c, pw, pm,
                    st.verdict(c, worst) if worst is not None else c["why"]))
    return out


def test_lines(title, names, judged):
    lines = [f"**{title}**", "",
             f"| | fitness | {names[0]} mean (n) | {names[1]} mean (n) | difference (95% CI) "
             "| p Welch (Holm) | p Mann-Whitney (Holm) | better (both p < 0.05 after Holm) |",
             "|---|---|---|---|---|---|---|---|"]
    for label, measure, a, b, c, pw, pm, verdict in judged:
        ci = ("-" if c["ci"] is None
              else f"{c['diff']:+.3f} ({c['ci'][0]:+.3f}, {c['ci'][1]:+.3f})")
        raw = lambda p, q: "-" if p is None else f"{p:.3g} ({q:.3g})"  # noqa: E731
        mean = lambda x: "-" if len(x) == 0 else f"{x.mean():.3f} ({len(x)})"  # noqa: E731
        lines.append(f"| {label} | {measure} | {mean(a)} | {mean(b)} | {ci} "
                     f"| {raw(c['p_welch'], pw)} | {raw(c['p_mw'], pm)} | {verdict} |")
    return lines


def compare_or_why(a, b, names):
    if len(a) == 0 or len(b) == 0:
        return {"higher": "-", "diff": None, "ci": None, "t": None, "p_welch": None, "u": None,
                "p_mw": None, "why": "n too small"}
    return st.compare(a, b, names=names)


def within(exps):
    """Per reading: NEAT-M against NEAT, the paper's question."""
    rows = []
    for key, name in READINGS:
        for measure, column in MEASURES:
            a, b = values(exps[key], "neatm", column), values(exps[key], "neat", column)
            rows.append((name, measure, a, b, compare_or_why(a, b, ("NEAT-M", "NEAT"))))
    return family(rows)


def between(exps):
    """Per method: the authors' code against the paper's words."""
    rows = []
    for m in ORDER:
        for measure, column in MEASURES:
            a, b = values(exps["code"], m, column), values(exps["words"], m, column)
            rows.append((METHOD_NAMES[m], measure, a, b,
                         compare_or_why(a, b, ("the code", "the words"))))
    return family(rows)


def answer(judged_within, judged_between):
    """The question in words: does NEAT-M beat NEAT under each reading, and does the reading
    change a method's result? Only what the tests say; too few runs say so."""
    by_reading = {}
    for label, measure, a, b, c, pw, pm, verdict in judged_within:
        by_reading.setdefault(label, {})[measure] = (verdict, len(a), len(b))
    lines = []
    for _, name in READINGS:
        v = by_reading[name]
        said = []
        for measure in ("maximum", "average"):
            verdict, na, nb = v[measure]
            if verdict == "n too small":
                said.append(f"on {measure} fitness it cannot be judged yet (n too small: {na} "
                            f"NEAT-M and {nb} NEAT runs)")
            elif verdict == "no spread to test":
                said.append(f"on {measure} fitness every run of each method scored alike "
                            f"(no spread to test: {na} NEAT-M and {nb} NEAT runs)")
            elif verdict.startswith("neither"):
                said.append(f"on {measure} fitness neither method is significantly better")
            else:
                said.append(f"on {measure} fitness {verdict} is significantly better")
        lines.append(f"- Under {name}: {'; '.join(said)}.")
    moved = [(label, measure, verdict) for label, measure, a, b, c, pw, pm, verdict
             in judged_between if verdict in ("the code", "the words")]
    judged = [v for *_, v in judged_between if v not in ("n too small", "no spread to test")]
    if moved:
        lines.append("- The reading changes results: " + "; ".join(
            f"{label}'s {measure} fitness is higher under {WHICH[v]}"
            for label, measure, v in moved) + ".")
    elif judged:
        lines.append("- No method's fitness differs significantly between the readings.")
    else:
        lines.append("- Whether the reading changes a method's result cannot be judged yet.")
    return lines


def figure(exps):
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), gridspec_kw={"width_ratios": [1, 1, 1.4]})
    labels, positions = [], []
    for i, (measure, column) in enumerate(MEASURES):
        ax = axes[i]
        pos = 0
        for key, name in READINGS:
            for m in ORDER:
                data = values(exps[key], m, column)
                if len(data):
                    box = ax.boxplot([data], positions=[pos], widths=0.6, patch_artist=True,
                                     medianprops={"color": "black"})
                    box["boxes"][0].set_facecolor(COLORS[m])
                    box["boxes"][0].set_alpha(0.45)
                    ax.plot(np.full(len(data), pos), data, "o", markerfacecolor="white",
                            markeredgecolor="black", markersize=3)
                if i == 0:
                    labels.append(f"{METHOD_NAMES[m]}\n{key}")
                    positions.append(pos)
                pos += 1
            pos += 0.5
        ax.set_xticks(positions)
        ax.set_xticklabels(labels, fontsize=8)
        ax.set_title(f"{measure} team fitness")
        ax.set_ylim(0, 1)
    ax = axes[2]
    for key, name in READINGS:
        for m in ORDER:
            runs = exps[key].runs(m)
            if not runs:
                continue
            curves = [np.maximum.accumulate([row["best_fitness"] for row in
                                             exps[key].rows(m, r["run"])]) for r in runs]
            n = min(len(c) for c in curves)
            median = np.median(np.array([c[:n] for c in curves]), axis=0)
            ax.plot(np.arange(n), median, STYLES[key], color=COLORS[m],
                    label=f"{METHOD_NAMES[m]}, {name} ({len(runs)})")
    ax.set_title("best-so-far fitness (median over runs)")
    ax.set_xlabel("generation")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=7, frameon=False)
    fig.text(0.5, -0.03, "words: the paper-text specs; code: the authors' code's reading "
             "(specs/original/). Boxes: quartiles; each run a point. Fitness normalised as in "
             "equation (2).", ha="center", fontsize=8)
    fig.tight_layout()
    return fig


def report(exps):
    judged_within, judged_between = within(exps), between(exps)
    env = exps["words"].label
    lines = [f"# The paper's comparison under two readings ({env})", "",
             f"- the paper's words: `{exps['words'].folder}`",
             f"- the authors' code: `{exps['code'].folder}`", ""]
    lines += summary_table(exps) + [""]
    lines += test_lines("NEAT-M against NEAT, per reading (Holm over these four)",
                        ("NEAT-M", "NEAT"), judged_within) + [""]
    lines += test_lines("The authors' code against the paper's words, per method (Holm over "
                        "these four)", ("code", "words"), judged_between) + [""]
    lines += ["**The answer**", ""] + answer(judged_within, judged_between)
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("words", help="results folder of the paper-text spec")
    parser.add_argument("code", help="results folder of the authors' code's spec")
    parser.add_argument("--out", default=".", help="where the table and figure go")
    args = parser.parse_args(argv)
    try:
        exps = {"words": Experiment(args.words), "code": Experiment(args.code)}
        if exps["words"].blocks != exps["code"].blocks:
            raise ResultsError(f"{args.words} and {args.code} are of different block mixes "
                               f"({exps['words'].mix}; {exps['code'].mix}): compare one "
                               "environment")
        text = report(exps)
        fig = figure(exps)
    except ResultsError as e:
        print(f"profiles.py: {e}", file=sys.stderr)
        sys.exit(2)
    os.makedirs(args.out, exist_ok=True)
    write_text(os.path.join(args.out, "profiles.md"), text)
    save_figure(fig, args.out, "profiles")
    print(text, end="")


if __name__ == "__main__":
    main()
