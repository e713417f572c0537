#!/usr/bin/env bash
# A scaled-down reproduction of the paper's three environments (Table II), NEAT-M against
# NEAT, then its Figure 2, t-tests, learning curves and table:
#   scripts/reproduce.sh [OUT]   runs into OUT/runs/env{1,2,3}, figures and table into OUT
#                                (default results/reproduce: docs/ is written only when asked,
#                                `scripts/reproduce.sh docs/results` remakes the committed ones)
# Resumable: run it again after an interruption and it goes on. The scale (the paper's is 20
# runs x 250 generations, population 100, 5 lifetimes of 10000 steps) is set below and can be
# changed through the environment (RUNS, GENERATIONS, POPULATION, EPOCHS, STEPS).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/reproduce}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
scale=(--runs "${RUNS:-10}" --generations "${GENERATIONS:-20}" --set neat.population="${POPULATION:-100}"
       --set epochs="${EPOCHS:-2}" --set sim.steps="${STEPS:-3000}")
for env in 1 2 3; do
    "$neatm" run "specs/table2_env$env.spec" "${scale[@]}" --out "$out/runs/env$env" --resume --quiet
done
runs=("$out/runs/env1" "$out/runs/env2" "$out/runs/env3")
"$python" analysis/figure2.py "${runs[@]}" --out "$out"
"$python" analysis/curves.py "${runs[@]}" --out "$out"
