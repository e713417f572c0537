#!/usr/bin/env bash
# Issue 20's study: environment 1 at the paper's own scale (250 generations, 100 genomes, 5
# lifetimes of 10,000 steps), both methods, under the paper-text specs (specs/table2_env1.spec)
# and the authors' code's reading (specs/original/table2_env1.spec), 10 runs a method each,
# into docs/results/paper/PROFILE/env1/ (the paper-scale issue counts them too).
#   scripts/original_study.sh [SLOT SLOTS]
# runs the jobs one after another on one core, nice'd: text neat 0, original neat 0, text
# neatm 0, original neatm 0, then run 1, ...; with SLOT SLOTS (e.g. 0 2 and 1 2, in two
# shells) every SLOTS-th job from SLOT, so two cores share the list. Every job is
# `--only METHOD:K --threads 1 --resume`: a finished run is left as it is, a stopped one goes
# on from its checkpoint. Commit each finished run folder (run.txt, generations.csv,
# champion.genome) as it lands, and the checkpoints of unfinished ones before stopping.
set -euo pipefail
cd "$(dirname "$0")/.."
slot=${1:-0}
slots=${2:-1}
neatm=${NEATM:-build/cli/neatm}
runs=${RUNS:-10}
job=0
for k in $(seq 0 $((runs - 1))); do
    for method in neat neatm; do
        for profile in text original; do
            if [ $((job % slots)) -eq "$slot" ]; then
                spec=specs/table2_env1.spec
                [ "$profile" = original ] && spec=specs/original/table2_env1.spec
                out=docs/results/paper/$profile/env1
                echo "original_study: $profile $method:$k"
                nice "$neatm" run "$spec" --only "$method:$k" --threads 1 --resume --quiet \
                    --out "$out"
            fi
            job=$((job + 1))
        done
    done
done
