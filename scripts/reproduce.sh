#!/usr/bin/env bash
# A scaled-down reproduction of the paper's three environments (Table II), NEAT-M against
# NEAT, then its Figure 2, t-tests and table into docs/results/. About 40 minutes on 2 cores.
# Scaled down from 20 runs x 250 generations, population 100, 5 lifetimes of 10000 steps to:
set -euo pipefail
cd "$(dirname "$0")/.."
scale=(--runs 6 --generations 35 --set epochs=3 --set sim.steps=2000 --set neat.population=40)
out=${1:-results/reproduce}
for env in 1 2 3; do
    build/cli/neatm run "specs/table2_env$env.spec" "${scale[@]}" --out "$out/env$env"
done
python3 analysis/figure2.py "$out/env1" "$out/env2" "$out/env3" --out docs/results
python3 analysis/curves.py "$out/env1" "$out/env2" "$out/env3" --out docs/results
