#!/usr/bin/env bash
# The sensitivity study of the paper's open choices (docs/results/sensitivity/README.md): each
# setting changed alone from the default model, both methods, all three environments, at one
# reduced scale; then its table and figure.
#   scripts/sensitivity.sh [OUT]   runs into OUT/runs, the table and figure into OUT (default
#                                  results/sensitivity: docs/ is written only when asked,
#                                  `scripts/sensitivity.sh docs/results/sensitivity` remakes it)
# Resumable: run it again after an interruption and it goes on (--resume). Each finished
# (setting, environment) folder holds only small files (summary.json, generations.csv,
# champion.genome, run.txt), meant to be committed as it finishes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/sensitivity}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
# The scale: the same for every setting (see the README there for what it is against the paper).
scale=(--runs "${RUNS:-4}" --generations "${GENERATIONS:-15}" --set neat.population="${POPULATION:-30}"
       --set epochs="${EPOCHS:-2}" --set sim.steps="${STEPS:-3000}")
# The model every setting departs from: two wheel motors at Table I's d_max (the study chose
# the spec default, 0.0013, from its results), waiting for help forever, robots outside the zone.
base=(--set sim.motion=differential --set sim.max_step=0.013 --set sim.wait_for_help=-1
      --set sim.robots_in_zone=false)
# name | the --set that makes it (empty: the default model)
settings=(
    "default|"   # the base model itself
    "vector|sim.motion=vector"
    "max_step_0.0013|sim.max_step=0.0013"
    "wait_500|sim.wait_for_help=500"
    "robots_in_zone|sim.robots_in_zone=true"
)
for entry in "${settings[@]}"; do
    name=${entry%%|*}
    set_arg=${entry#*|}
    extra=()
    [ -n "$set_arg" ] && extra=(--set "$set_arg")
    for env in 1 2 3; do
        dir=$out/runs/$name/env$env
        if [ -f "$dir/summary.json" ] && [ ! -f "$dir/.running" ]; then
            continue
        fi
        mkdir -p "$dir"
        touch "$dir/.running"
        echo "sensitivity: $name env$env" >&2
        "$neatm" run "specs/table2_env$env.spec" "${scale[@]}" "${base[@]}" "${extra[@]}" --out "$dir" \
            --resume --quiet
        rm -f "$dir/.running"
    done
done
"$python" analysis/sensitivity.py "$out/runs" --out "$out"
