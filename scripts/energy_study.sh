#!/usr/bin/env bash
# The cost of a body (issue 13; docs/model.md 11): NEAT-M in environment 1 with no battery and
# with one whose drain grows with the sensors, then the figure and table of
# docs/results/energy/:
#   scripts/energy_study.sh [OUT]        (default results/energy; docs/results/energy remakes the
#                                     committed ones: docs/ is written only when asked)
# Resumable: run it again after an interruption and it goes on. The scale and the battery are
# set below and can be changed through the environment (RUNS, GENERATIONS, POPULATION, EPOCHS,
# STEPS; CAPACITY, PER_SENSOR, PER_RANGE, PER_FOV). The battery holds one lifetime of idle
# drain, so a body without cone sensors lives the whole lifetime and every sensor shortens it.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/energy}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
steps=${STEPS:-3000}
scale=(--runs "${RUNS:-5}" --generations "${GENERATIONS:-20}"
       --set neat.population="${POPULATION:-100}" --set epochs="${EPOCHS:-2}"
       --set sim.steps="$steps" --set 'methods=[neatm]')
battery=(--set energy.capacity="${CAPACITY:-$steps}" --set energy.per_sensor="${PER_SENSOR:-0.05}"
         --set energy.per_range="${PER_RANGE:-0.25}" --set energy.per_fov="${PER_FOV:-0.1}")
"$neatm" run specs/table2_env1.spec "${scale[@]}" --out "$out/off" --resume --quiet
"$neatm" run specs/table2_env1.spec "${scale[@]}" "${battery[@]}" --out "$out/on" --resume --quiet
"$python" analysis/energy.py "$out/off" "$out/on" --out "$out"
