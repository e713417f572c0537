#!/usr/bin/env python3
"""neat-python on double pole balancing with velocities, beside neatm's pole_markov
(docs/results/pole/README.md). neat-python ships no double pole example, so this drives it on
the same task: NEAT's own cart physics (CartPole::step and rk4, transliterated), its inputs,
start state and force, fitness the steps balanced, solved at 100,000 steps; evaluations
counted as neatm counts them (the genomes before the generation's first solver, plus it).

    python3 scripts/pole_neat_python.py RUNS [--out FILE]      (needs pip's neat-python)

Its settings are those of neat-python's own examples where the paper gives none, and the
paper's where it does (population 150, c1 = c2 = 1, c3 = 0.4 against a threshold of 3,
add-node 0.03, add-link 0.05, stagnation 15). Slow: pure Python, about 3 minutes for a run
of 300 generations."""
import argparse
import math
import os
import sys
import tempfile

import neat

GRAVITY, MASSCART, FORCE_MAG, MUP, TAU = -9.8, 1.0, 10.0, 0.000002, 0.01
LENGTH_1, MASSPOLE_1, LENGTH_2, MASSPOLE_2 = 0.5, 0.1, 0.05, 0.01
FAIL = 36.0 * math.pi / 180.0
STEPS = 100000


def derivs(force, st):
    c1, s1, c2, s2 = math.cos(st[2]), math.sin(st[2]), math.cos(st[4]), math.sin(st[4])
    g1, g2 = GRAVITY * s1, GRAVITY * s2
    ml1, ml2 = LENGTH_1 * MASSPOLE_1, LENGTH_2 * MASSPOLE_2
    t1, t2 = MUP * st[3] / ml1, MUP * st[5] / ml2
    f1 = ml1 * st[3] * st[3] * s1 + 0.75 * MASSPOLE_1 * c1 * (t1 + g1)
    f2 = ml2 * st[5] * st[5] * s2 + 0.75 * MASSPOLE_2 * c2 * (t2 + g2)
    m1 = MASSPOLE_1 * (1 - 0.75 * c1 * c1)
    m2 = MASSPOLE_2 * (1 - 0.75 * c2 * c2)
    xacc = (force + f1 + f2) / (m1 + m2 + MASSCART)
    return (st[1], xacc, st[3], -0.75 * (xacc * c1 + g1 + t1) / LENGTH_1,
            st[5], -0.75 * (xacc * c2 + g2 + t2) / LENGTH_2)


def rk4(force, y):
    k1 = derivs(force, y)
    k2 = derivs(force, [y[i] + 0.5 * TAU * k1[i] for i in range(6)])
    k3 = derivs(force, [y[i] + 0.5 * TAU * k2[i] for i in range(6)])
    k4 = derivs(force, [y[i] + TAU * k3[i] for i in range(6)])
    return [y[i] + TAU / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) for i in range(6)]


def balance(net):
    s = [0.0, 0.0, 0.07, 0.0, 0.0, 0.0]
    for step in range(STEPS):
        out = net.activate((s[0] / 4.8, s[1] / 2, s[2] / 0.52, s[3] / 2, s[4] / 0.52, s[5] / 2))
        force = (out[0] - 0.5) * 2 * FORCE_MAG
        s = rk4(force, rk4(force, s))
        if abs(s[0]) > 2.4 or abs(s[2]) > FAIL or abs(s[4]) > FAIL:
            return step
    return STEPS


CONFIG = """
[NEAT]
no_fitness_termination = False
fitness_criterion     = max
fitness_threshold     = {steps}
pop_size              = 150
reset_on_extinction   = False
seed                  = {seed}

[DefaultGenome]
num_inputs            = 6
num_hidden            = 0
num_outputs           = 1
initial_connection    = full_direct
feed_forward          = True
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient   = 0.4
conn_add_prob         = 0.05
conn_delete_prob      = 0.0
node_add_prob         = 0.03
node_delete_prob      = 0.0
activation_default    = sigmoid
activation_options    = sigmoid
activation_mutate_rate = 0.0
aggregation_default   = sum
aggregation_options   = sum
aggregation_mutate_rate = 0.0
bias_init_mean        = 0.0
bias_init_stdev       = 1.0
bias_replace_rate     = 0.1
bias_mutate_rate      = 0.8
bias_mutate_power     = 0.5
bias_max_value        = 8.0
bias_min_value        = -8.0
response_init_mean    = 1.0
response_init_stdev   = 0.0
response_replace_rate = 0.0
response_mutate_rate  = 0.0
response_mutate_power = 0.0
response_max_value    = 1.0
response_min_value    = 1.0
weight_max_value      = 8
weight_min_value      = -8
weight_init_mean      = 0.0
weight_init_stdev     = 1.0
weight_mutate_rate    = 0.8
weight_replace_rate   = 0.1
weight_mutate_power   = 0.5
enabled_default       = True
enabled_mutate_rate   = 0.01

[DefaultSpeciesSet]
compatibility_threshold = 3.0

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = 15
species_elitism      = 1

[DefaultReproduction]
elitism            = 1
survival_threshold = 0.2
"""


def one_run(seed, max_generations):
    with tempfile.NamedTemporaryFile("w", suffix=".cfg", delete=False) as f:
        f.write(CONFIG.format(steps=STEPS, seed=seed))
        path = f.name
    config = neat.Config(neat.DefaultGenome, neat.DefaultReproduction,
                         neat.DefaultSpeciesSet, neat.DefaultStagnation, path)
    os.unlink(path)
    pop = neat.Population(config)
    state = {"evaluations": 0, "solved_at": None}

    def evaluate(genomes, config):
        for _, g in genomes:
            state["evaluations"] += 1
            g.fitness = balance(neat.nn.FeedForwardNetwork.create(g, config))
            if g.fitness >= STEPS and state["solved_at"] is None:
                state["solved_at"] = state["evaluations"]

    pop.run(evaluate, max_generations)
    return state["solved_at"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", type=int)
    p.add_argument("--generations", type=int, default=300)
    p.add_argument("--out")
    a = p.parse_args()
    results = []
    for run in range(a.runs):
        results.append(one_run(run + 1, a.generations))
        print(f"run {run}: {results[-1]}", file=sys.stderr)
    solved = [r for r in results if r is not None]
    mean = sum(solved) / len(solved) if solved else float("nan")
    line = (f"neat-python {neat.__version__ if hasattr(neat, '__version__') else ''}: "
            f"{len(solved)}/{a.runs} solved, mean evaluations {mean:,.0f}, each {results}\n")
    sys.stdout.write(line)
    if a.out:
        with open(a.out, "w") as f:
            f.write(line)


if __name__ == "__main__":
    main()
