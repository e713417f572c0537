#!/usr/bin/env python3
"""Evolve, replay and plot, notebook style: a small gathering experiment run from Python with a
live progress line, its best team replayed step by step in a world built from the spec and
the champion genome, an HTML replay page, and a figure (fitness over generations, the
team's paths and the blocks it gathered). Needs numpy and matplotlib.

    python3 python/examples/evolve_and_replay.py --out /tmp/evolve    # about a minute

Each cell below (# %%) can be run alone in an editor that knows them.
"""
# %% Set up
import argparse
import csv
import os

import numpy as np

import neatm  # pip install . (the repository root), or PYTHONPATH=python

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description="Evolve a small gathering team, replay, plot.")
parser.add_argument("--spec", default=os.path.join(here, "..", "..", "specs", "quick.spec"))
parser.add_argument("--out", default="evolve_and_replay")
parser.add_argument("--generations", type=int, default=10)
parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="any spec key, e.g. --set neat.population=20")
args = parser.parse_args()

# %% Load the spec: one run of NEAT-M, shortened
spec = neatm.load_spec(args.spec, ["runs=1", "methods=[neatm]",
                                   "generations=%d" % args.generations] + args.set)
print(spec)

# %% Evolve, with a progress line per generation
results = os.path.join(args.out, "results")


def progress(p):
    print("\r%s run %d: generation %d/%d, best fitness %.3f" % (
        p.method, p.run, p.generation + 1, p.generations, p.best_fitness),
        end="\n" if p.run_finished else "", flush=True)


neatm.run_experiment(spec, results, progress=progress, resume=True)

# %% The champion, and the run it came from
run_dir = os.path.join(results, "neatm", "run-00")
champion = neatm.load_genome(os.path.join(run_dir, "champion.genome"))
run_seed, generation = neatm.run_origin(os.path.join(run_dir, "run.txt"))
print(champion)
for s in champion.sensors:
    print("  %-10s bearing %+.2f  orientation %+.2f  fov %.2f  range %.2f" % (
        s["type"], s["bearing"], s["orientation"], s["fov"], s["range"]))

# %% Replay its first lifetime step by step, recording where every robot goes
world = neatm.World(spec, champion, run_seed=run_seed, generation=generation, epoch=0)
blocks_at_start = world.blocks
paths = [world.robots]
while not world.done:
    world.step(10)
    paths.append(world.robots)
paths = np.stack(paths)                       # (frames, robots) of (x, y, heading, block)
fitness = world.fitness
print("first lifetime: %d steps, %.0f%% of the value gathered, fitness %.3f" % (
    fitness["steps"], fitness["task_performance"], fitness["normalized"]))
replayed = neatm.replay(spec, champion, run_seed, generation)
print("over all %d lifetimes: fitness %.3f, as the run recorded (%.3f)" % (
    replayed["epochs"], replayed["fitness"], champion.fitness))
assert replayed["epoch"][0] == fitness  # the world stepped here is the one replay lived
print("sensor readings of robot 0 at the end:", np.round(world.sensors(0), 3))

# %% The same lifetime as an HTML page
page = os.path.join(args.out, "team.html")
neatm.save_replay_html(spec, champion, page, run_seed, generation)
print("replay page:", page)

# %% Plot: fitness over generations, then the team's paths
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

with open(os.path.join(run_dir, "generations.csv")) as f:
    rows = list(csv.DictReader(f))
fig, (curve, arena) = plt.subplots(1, 2, figsize=(11, 5))
curve.plot([int(r["generation"]) for r in rows], [float(r["best_fitness"]) for r in rows],
           label="best")
curve.plot([int(r["generation"]) for r in rows], [float(r["mean_fitness"]) for r in rows],
           label="mean")
curve.set_xlabel("generation")
curve.set_ylabel("fitness (equation 2, normalised)")
curve.legend()

sim = spec.gathering.sim
arena.add_patch(plt.Rectangle((sim.zone_x0, sim.zone_y0), sim.zone_x1 - sim.zone_x0,
                              sim.zone_y1 - sim.zone_y0, color="gold", alpha=0.4))
for r in range(paths.shape[1]):
    arena.plot(paths[:, r]["x"], paths[:, r]["y"], lw=0.7)
end = world.blocks
arena.scatter(blocks_at_start["x"], blocks_at_start["y"], marker="s", c="grey", label="start")
arena.scatter(end["x"], end["y"], marker="s", c=np.where(end["gathered"], "green", "red"),
              label="end (green: gathered)")
arena.set_xlim(0, sim.width)
arena.set_ylim(0, sim.height)
arena.set_aspect("equal")
arena.set_title("the champion's team, first lifetime")
arena.legend(loc="upper right", fontsize="small")
figure = os.path.join(args.out, "evolve_and_replay.png")
fig.tight_layout()
fig.savefig(figure, dpi=100)
print("figure:", figure)
