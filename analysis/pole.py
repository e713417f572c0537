#!/usr/bin/env python3
"""The double pole balancing study's table (scripts/pole_study.sh): per task, runs solved and
the evaluations a solution took, beside the NEAT paper's figures (Stanley & Miikkulainen 2002,
Table 1 and section 5.3: 3,600 evaluations with velocities, 33,184 without).

    python3 analysis/pole.py RUNS_DIR [--out FILE]

RUNS_DIR holds markov/ and nonmarkov/, each a `neatm run` results folder."""
import argparse
import json
import os
import statistics
import sys

PAPER = {"markov": 3600, "nonmarkov": 33184}
LABEL = {"markov": "with velocities (`pole_markov`)",
         "nonmarkov": "without velocities (`pole_nonmarkov`)"}


def task_row(folder, task):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    records = summary["records"]
    evals = [r["evaluations"] for r in records if r["solved"]]
    hidden = [r["solution_hidden_nodes"] for r in records if r["solved"]]
    gens = [r["generations"] for r in records]
    row = {
        "task": task,
        "runs": len(records),
        "solved": len(evals),
        "mean": statistics.mean(evals) if evals else None,
        "median": statistics.median(evals) if evals else None,
        "sd": statistics.stdev(evals) if len(evals) > 1 else None,
        "min": min(evals) if evals else None,
        "max": max(evals) if evals else None,
        "hidden": statistics.mean(hidden) if hidden else None,
        "cap": max(gens) * summary["population"],
        "population": summary["population"],
    }
    return row


def fmt(v, digits=0):
    if v is None:
        return "-"
    return f"{v:,.{digits}f}"


def table(rows):
    out = ["| task | population | runs | solved | mean evaluations | median | sd | min - max "
           "| hidden nodes of the solutions | NEAT paper |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {LABEL[r['task']]} | {r['population']} | {r['runs']} | {r['solved']} | "
                   f"{fmt(r['mean'])} | {fmt(r['median'])} | {fmt(r['sd'])} | "
                   f"{fmt(r['min'])} - {fmt(r['max'])} | {fmt(r['hidden'], 2)} | "
                   f"{PAPER[r['task']]:,} |")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs_dir")
    p.add_argument("--out", help="write the table here as well as to stdout")
    a = p.parse_args()
    rows = [task_row(os.path.join(a.runs_dir, t), t) for t in ("markov", "nonmarkov")
            if os.path.exists(os.path.join(a.runs_dir, t, "summary.json"))]
    if not rows:
        sys.exit(f"{a.runs_dir}: no markov/summary.json or nonmarkov/summary.json")
    text = table(rows)
    sys.stdout.write(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
