#!/usr/bin/env bash
# Double pole balancing, the NEAT paper's benchmark (docs/results/pole/README.md): RUNS runs of
# specs/pole_markov.spec and of specs/pole_nonmarkov.spec, then the table of solved runs and
# evaluations beside the paper's figures.
#   scripts/pole_study.sh [OUT]      (default docs/results/pole/runs)
# RUNS (default 50) and THREADS (default 1) from the environment. Resumable: run it again
# after an interruption and it goes on (--resume). Every file it leaves is small.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/results/pole/runs}
neatm=${NEATM:-build/cli/neatm}
runs=${RUNS:-50}
threads=${THREADS:-1}
for task in markov nonmarkov; do
    echo "pole_study: pole_$task, $runs runs" >&2
    "$neatm" run "specs/pole_$task.spec" --runs "$runs" --threads "$threads" --out "$out/$task" \
        --resume --quiet
done
python3 analysis/pole.py "$out" --out "$(dirname "$out")/table.md"
