#!/usr/bin/env bash
# Heterogeneous teams (issue 13; docs/model.md 11): NEAT-M in environment 1 with a
# homogeneous team (team.roles 1) against 2 and 4 roles, then the figure and table of
# docs/results/roles/:
#   scripts/roles_study.sh [OUT]        (default docs/results/roles)
# Resumable: run it again after an interruption and it goes on. Every condition evaluates the
# same number of genomes a generation (EVALUATIONS, shared among the roles: K roles of
# EVALUATIONS / K genomes each), so the conditions cost about the same. The scale can be
# changed through the environment (RUNS, GENERATIONS, EVALUATIONS, EPOCHS, STEPS, ROLES).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/results/roles}
neatm=${NEATM:-build/cli/neatm}
python=${NEATM_PYTHON:-.venv/bin/python3} # the analysis packages: scripts/setup.sh's .venv
evaluations=${EVALUATIONS:-60}
folders=()
for k in ${ROLES:-1 2 4}; do
    "$neatm" run specs/table2_env1.spec --runs "${RUNS:-5}" --generations "${GENERATIONS:-20}" \
        --set neat.population=$((evaluations / k)) --set team.roles="$k" \
        --set epochs="${EPOCHS:-2}" --set sim.steps="${STEPS:-3000}" --set 'methods=[neatm]' \
        --out "$out/roles-$k" --resume --quiet
    folders+=("$out/roles-$k")
done
"$python" analysis/roles.py "${folders[@]}" --out "$out"
