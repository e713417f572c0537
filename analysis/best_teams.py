#!/usr/bin/env python3
"""Each run's best team beside the paper's fittest teams, and what the runs cost.

    python3 analysis/best_teams.py RESULTS... [--out DIR]

RESULTS are folders of gathering experiments. Prints, and writes to DIR/best_teams.md, one
table per folder: for each run its best team's fitness, task performance and the generation
it appeared in, its champion's body (sensors by type with their FOV and range, hidden nodes,
links; a team of several roles each role's) and the run's core-hours (its wall-clock time
times its threads); under it, for a folder of one of the paper's environments, the paper's
own description of its fittest team (section VI) and, for every folder, the total cost in
core-hours. The data are summary.json's records and each run's generations.csv (its
generation_seconds, times the threads of spec.resolved.yaml).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results import METHOD_NAMES, PAPER, ResultsError, load, write_text  # noqa: E402

# The paper's fittest NEAT-M teams in its words (section VI); PAPER has their task
# performance and generation. Environment 3's body is only "of comparable complexity to that
# evolved in environment 1".
PAPER_BODIES = {
    1: "3 IR and 3 ultrasonic sensors wired straight to the two motors (no hidden node); its "
       "IR sensor 1 at bearing 0.88 rad, orientation 1.57 rad, FOV 1.36 rad, range 0.38",
    2: "4 IR and 4 ultrasonic sensors, 16 hidden nodes",
    3: "of comparable complexity to environment 1's",
}
TYPE_LABELS = {"ir": "IR", "ultrasonic": "ultrasonic", "light": "light"}


def body(champion):
    """A champion's sensors in words, by type in order of first appearance: "2 IR (FOV 0.01,
    range 1), 1 ultrasonic (FOV 0.93, range 0.1)"; "none" for a body without sensors."""
    by_type = {}
    for s in champion.get("sensors", []):
        entry = by_type.setdefault(s["type"], [0, s.get("fov"), s.get("range")])
        entry[0] += 1
    if not by_type:
        return "none"
    return ", ".join(f"{n} {TYPE_LABELS.get(t, t)} (FOV {fov:.3g}, range {rng:.3g})"
                     for t, (n, fov, rng) in by_type.items())


def team(record):
    """A run's best team in words: (its sensors, hidden nodes, links); a team of several roles
    (summary.json's "team") role by role, "role 0: ...; role 1: ..." and "0 / 1"."""
    members = record.get("team") or [record.get("champion", {})]
    if len(members) == 1:
        m = members[0]
        return body(m), str(m.get("hidden_nodes", "?")), str(m.get("connections", "?"))
    return ("; ".join(f"role {k}: {body(m)}" for k, m in enumerate(members)),
            " / ".join(str(m.get("hidden_nodes", "?")) for m in members),
            " / ".join(str(m.get("connections", "?")) for m in members))


def run_hours(exp, method, run):
    """Core-hours of one run: its generations' wall-clock seconds (a resumed run's pause is
    not in them) times the threads the folder's spec gives (threads 0, every core: the count
    summary.json says neatm resolved it to). On a core shared with other work this is more
    than the CPU time the run used."""
    threads = exp.spec.get("threads", "1")
    try:
        threads = int(threads)
    except ValueError:
        threads = 1
    if threads < 1:
        try:
            threads = max(1, int(exp.summary.get("threads", 1)))
        except (TypeError, ValueError):
            threads = 1
    seconds = sum(r.get("generation_seconds", 0.0) or 0.0 for r in exp.rows(method, run))
    return seconds * threads / 3600.0


def table(exp):
    """The folder's table of best teams (Markdown), then the paper's and the cost."""
    lines = [f"### {exp.label}: `{exp.folder}`", "",
             "| method | run | best team's fitness | task performance | generation | "
             "its sensors | hidden nodes | links | core-hours |",
             "|---|---|---|---|---|---|---|---|---|"]
    total = 0.0
    for method in exp.methods:
        for r in sorted(exp.runs(method), key=lambda r: r["run"]):
            sensors, hidden, links = team(r)
            hours = run_hours(exp, method, r["run"])
            total += hours
            lines.append(
                f"| {METHOD_NAMES.get(method, method)} | {r['run']} | {r['best_fitness']:.3f} | "
                f"{r['best_task_performance']:g}% | {r['best_generation']} | {sensors} | "
                f"{hidden} | {links} | {hours:.2f} |")
    lines.append("")
    env = exp.environment
    if env in PAPER and not exp.scale_differences():
        ours = [r for r in exp.runs("neatm")]
        best = max(ours, key=lambda r: r["best_fitness"]) if ours else None
        paper_perf, paper_gen = PAPER[env]["neatm"]
        line = (f"The paper's fittest NEAT-M team of environment {env}: {PAPER_BODIES[env]}; "
                f"{paper_perf}% at generation {paper_gen}.")
        if best:
            sensors, hidden, _ = team(best)
            line += (f" Ours: run {best['run']}, {sensors}, {hidden} hidden nodes; "
                     f"{best['best_task_performance']:g}% at generation {best['best_generation']}.")
        lines += [line, ""]
    n_runs = sum(len(exp.runs(m)) for m in exp.methods)
    lines += [f"Cost: {total:.1f} core-hours for its {n_runs} finished runs.", ""]
    return "\n".join(lines)


def text_of(experiments):
    return "\n".join(table(e) for e in experiments)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results folders of gathering runs")
    parser.add_argument("--out", default=".", help="where best_teams.md goes")
    args = parser.parse_args(argv)
    try:
        experiments = load(args.results)
        text = text_of(experiments)
    except ResultsError as e:
        sys.exit(f"best_teams: {e}")
    os.makedirs(args.out, exist_ok=True)
    write_text(os.path.join(args.out, "best_teams.md"), text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
