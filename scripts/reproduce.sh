#!/usr/bin/env bash
# A scaled-down reproduction of the paper's three environments (Table II), NEAT-M against
# NEAT, then its Figure 2, t-tests, learning curves and table into docs/results/:
#   scripts/reproduce.sh [OUT]        (default docs/results/runs: nothing is written outside docs/)
# Resumable: run it again after an interruption and it goes on. The scale (the paper's is 20
# runs x 250 generations, population 100, 5 lifetimes of 10000 steps) is set below and can be
# changed through the environment (RUNS, GENERATIONS, POPULATION, EPOCHS, STEPS).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/results/runs}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
scale=(--runs "${RUNS:-10}" --generations "${GENERATIONS:-20}" --set neat.population="${POPULATION:-100}"
       --set epochs="${EPOCHS:-2}" --set sim.steps="${STEPS:-3000}")
for env in 1 2 3; do
    "$neatm" run "specs/table2_env$env.spec" "${scale[@]}" --out "$out/env$env" --resume --quiet
done
"$python" analysis/figure2.py "$out/env1" "$out/env2" "$out/env3" --out docs/results
"$python" analysis/curves.py "$out/env1" "$out/env2" "$out/env3" --out docs/results
