#!/usr/bin/env python3
"""The summary of a run of NEAT's own C++ code (scripts/neat_cpp_peer.sh), from the lines of
its output the script keeps: per run whether it was solved, its evaluations as NEAT counts
them (pop_size * (gen - 1) + the winner's number, the same count as neatm's), and for the pole
tasks the species of each generation ("Number of Species", printed by Population::epoch) and,
without velocities, the tested champion's damping fitness and generalisation score.

    python3 analysis/neat_cpp_log.py TASK LOG      (TASK: nonmarkov, markov or xor)"""
import re
import statistics as st
import sys


def pct(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))]


def pole(lines, task):
    runs, evals, cur, tail = [], None, None, None
    for line in lines:
        if line.startswith("RUN #"):
            cur = {"species": [], "champ": [], "win": None}
            runs.append(cur)
        elif line.startswith("Number of Species") and cur is not None:
            cur["species"].append(int(line.split()[-1]))
        elif line.startswith("Champ fitness") and cur is not None:
            cur["champ"].append(float(line.split()[-1]))
        elif "champ wins" in line and cur is not None:
            cur["win"] = (int(re.search(r"= (\d+)", line).group(1)), cur["champ"][-1])
        elif line.startswith("Winner evals"):
            tail = []
        elif line.startswith("Failures"):
            evals, tail = tail, None
        elif tail is not None and re.fullmatch(r"\d+", line):
            tail.append(int(line))
    solved = [e for e in evals or [] if e > 0]
    out = [f"NEAT 1.2.1, {task}: {len(solved)} of {len(runs)} runs solved"]
    if solved:
        out.append(f"evaluations of the solved runs: mean {st.mean(solved):,.0f}, median "
                   f"{st.median(solved):,.0f}, min {min(solved):,} max {max(solved):,}")
    later = [n for r in runs for n in r["species"][10:]]
    if later:
        out.append(f"species from the 11th generation on: median {st.median(later):.0f}, "
                   f"10th-90th percentile {pct(later, 0.1)}-{pct(later, 0.9)}")
    wins = [r["win"] for r in runs if r["win"]]
    if wins:
        g = [w[0] for w in wins]
        d = [w[1] for w in wins]
        out.append(f"solutions: generalisation {min(g)}-{max(g)} of 625 (mean {st.mean(g):.0f}), "
                   f"damping fitness {min(d):.3f}-{max(d):.3f} (mean {st.mean(d):.3f})")
    failed = [max(r["champ"]) for r in runs if not r["win"] and r["champ"]]
    if task == "nonmarkov" and failed:
        out.append("failed runs' best tested damping fitness: " +
                   ", ".join(f"{f:.3f}" for f in failed))
    return out


def xor(lines):
    runs, cur, want = [], None, None
    for line in lines:
        if line.startswith("RUN #"):
            cur = {}
            runs.append(cur)
        elif line.startswith(("Nodes:", "Genes:", "Evals")):
            want = line.split(":")[0].split()[0].lower()
        elif want and cur is not None and re.fullmatch(r"\d+", line):
            cur[want] = int(line)
            want = None
    finished = [r for r in runs if "evals" in r]
    solved = [r for r in finished if r["evals"] > 0]
    out = [f"NEAT 1.2.1, xor: {len(solved)} of {len(runs)} runs solved "
           f"({len(runs) - len(finished)} cut off after 60 s)"]
    if solved:
        out.append(f"evaluations of the solved runs: mean {st.mean(r['evals'] for r in solved):,.0f}"
                   f", median {st.median(r['evals'] for r in solved):,.0f}")
        out.append("hidden nodes of the solutions (nodes - 4): mean "
                   f"{st.mean(r['nodes'] - 4 for r in solved):.2f}")
    return out


def main():
    task, log = sys.argv[1], sys.argv[2]
    lines = open(log, errors="replace").read().splitlines()
    print("\n".join(xor(lines) if task == "xor" else pole(lines, task)))


if __name__ == "__main__":
    main()
