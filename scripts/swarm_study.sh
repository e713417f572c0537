#!/usr/bin/env bash
# The gathering task at swarm scale (issue 13): specs/swarm.spec (500 robots, 25 times
# environment 1) against environment 1 at the same scaled-down budget, both methods, then the
# learning curves and the cost per generation of docs/results/swarm/:
#   scripts/swarm_study.sh [OUT]        (default results/swarm; docs/results/swarm remakes the
#                                     committed ones: docs/ is written only when asked)
# Resumable. The budget is set below and can be changed through the environment (RUNS,
# GENERATIONS, POPULATION, EPOCHS, STEPS); the paper's (population 100, 5 lifetimes of 10000
# steps) costs 100 x 5 x 10000 / (POPULATION x EPOCHS x STEPS) times a generation here.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/swarm}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
scale=(--runs "${RUNS:-2}" --generations "${GENERATIONS:-15}"
       --set neat.population="${POPULATION:-30}" --set epochs="${EPOCHS:-1}"
       --set sim.steps="${STEPS:-5000}")
"$neatm" run specs/table2_env1.spec "${scale[@]}" --out "$out/env1" --resume --quiet
"$neatm" run specs/swarm.spec "${scale[@]}" --out "$out/swarm" --resume --quiet
"$python" analysis/swarm.py "$out/env1" "$out/swarm" --out "$out"
