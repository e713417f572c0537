#!/usr/bin/env python3
"""The solutions of a pole_nonmarkov results folder (scripts/pole_study.sh): for each solved
run, its solution's damping fitness (the fitness it was selected by), hidden nodes, and how
many of Gruau's 625 generalisation starts it holds for 1,000 steps (the pass mark is 200),
recomputed by the task's own solution test through libneatm; and the species per generation
of every run (species.csv).

    python3 analysis/pole_solutions.py RUNS/nonmarkov [--out FILE]"""
import argparse
import csv
import ctypes
import glob
import json
import os
import statistics as st
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import neatm  # noqa: E402  (the source tree's package, on this build's library)
from neatm import _lib  # noqa: E402

lib = neatm.core.lib
P = ctypes.POINTER
SOLUTION_TEST = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, P(_lib.Network), P(_lib.Genome))
_fn = ctypes.c_void_p


class Task(ctypes.Structure):
    """include/neatm/task.h's neatm_task, as far as solution_test."""
    _fields_ = [("name", ctypes.c_char_p), ("help", ctypes.c_char_p),
                ("params_size", ctypes.c_size_t), ("params", ctypes.c_void_p),
                ("n_params", ctypes.c_int), ("defaults", _fn), ("check", _fn),
                ("n_inputs", ctypes.c_int), ("n_outputs", ctypes.c_int),
                ("has_body", ctypes.c_int), ("configure", _fn), ("evaluate", _fn),
                ("columns", ctypes.c_void_p), ("n_columns", ctypes.c_int),
                ("generation_values", _fn), ("summary_fields", _fn),
                ("solution_test", SOLUTION_TEST)]


lib.neatm_task_find.restype = P(Task)
lib.neatm_task_find.argtypes = [ctypes.c_char_p]
lib.neatm_network_compile_recurrent.restype = P(_lib.Network)
lib.neatm_network_compile_recurrent.argtypes = [P(_lib.Genome), ctypes.c_double]
lib.neatm_network_destroy.argtypes = [P(_lib.Network)]


def starts_held(task, genome, slope, bias):
    net = lib.neatm_network_compile_recurrent(genome._p, slope)
    net.contents.bias = bias
    held = task.solution_test(None, net, genome._p)
    lib.neatm_network_destroy(net)
    return held


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder")
    p.add_argument("--out")
    a = p.parse_args()
    spec = neatm.load_spec(os.path.join(a.folder, "spec.resolved.yaml"))
    slope, bias = spec._s.neat.slope, spec._s.neat.bias_value
    task = lib.neatm_task_find(b"pole_nonmarkov").contents
    records = json.load(open(os.path.join(a.folder, "summary.json")))["records"]
    lines, held, damping, species = [], [], [], []
    for r in records:
        run = os.path.join(a.folder, r["method"], "run-%02d" % r["run"])
        with open(os.path.join(run, "species.csv")) as f:
            by_gen = {}
            for row in csv.DictReader(f):
                by_gen[int(row["generation"])] = by_gen.get(int(row["generation"]), 0) + 1
        species += [n for g, n in by_gen.items() if g >= 10]
        if not r["solved"]:
            lines.append(f"run {r['run']:2d}: not solved in {r['generations']} generations, best "
                         f"damping fitness {r['best_fitness']:.3f}")
            continue
        g = neatm.load_genome(os.path.join(run, "champion.genome"))
        h = starts_held(task, g, slope, bias)
        held.append(h)
        damping.append(r["best_fitness"])
        lines.append(f"run {r['run']:2d}: solved at {r['evaluations']:,} evaluations, damping "
                     f"fitness {r['best_fitness']:.3f}, {r['solution_hidden_nodes']} hidden, "
                     f"{h} of 625 starts held")
    s = sorted(species)
    out = [f"{len(held)} of {len(records)} runs solved"]
    if held:
        out.append(f"solutions: {min(held)}-{max(held)} of 625 starts held (mean "
                   f"{st.mean(held):.0f}; pass mark 200), damping fitness "
                   f"{min(damping):.3f}-{max(damping):.3f} (mean {st.mean(damping):.3f})")
    if s:
        out.append(f"species from the 11th generation on: median {st.median(s):.0f}, "
                   f"10th-90th percentile {s[len(s) // 10]}-{s[9 * len(s) // 10]}")
    text = "\n".join(out + [""] + lines) + "\n"
    sys.stdout.write(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
