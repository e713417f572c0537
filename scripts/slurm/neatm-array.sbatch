#!/usr/bin/env bash
# One task of a Slurm job array over a spec's (method, run) pairs: task i runs method i / runs,
# run i % runs, with --only into the shared results folder DIR (--resume: a task requeued or
# submitted again goes on from its checkpoint, and a finished run is skipped). The tasks share
# DIR safely: each locks its own run folder, removes only its own temporaries and leaves
# summary.json to `neatm summarize DIR`, which submit.sh runs as a dependent job.
#
#   sbatch --array=0-$((METHODS * RUNS - 1)) neatm-array.sbatch SPEC DIR [--set KEY=VALUE]...
#
# scripts/slurm/submit.sh does that and the summary job in one command. NEATM names the
# neatm to run (default: neatm on PATH), NEATM_PLUGINS the plugins whose tasks it loads; DIR
# must be on a filesystem every node shares.
#SBATCH --job-name=neatm
#SBATCH --cpus-per-task=1
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=0-N $0 SPEC DIR [--set KEY=VALUE]..." >&2; exit 2; }
spec=$1
out=$2
shift 2
neatm=${NEATM:-neatm}
task=${SLURM_ARRAY_TASK_ID:?"not a Slurm array task: submit with sbatch --array (see scripts/slurm/submit.sh)"}

# The methods and runs as the spec resolves them, in the spec's order.
resolved=$("$neatm" show "$spec" "$@")
read -ra methods <<<"$(sed -n 's/^methods: \[\(.*\)\]$/\1/p' <<<"$resolved" | tr -d ,)"
runs=$(sed -n 's/^runs: \([0-9]*\)$/\1/p' <<<"$resolved")
jobs=$((${#methods[@]} * runs))
if [ "$task" -ge "$jobs" ]; then
    echo "neatm-array: task $task is beyond the spec's $jobs (method, run) pairs (--array=0-$((jobs - 1)))" >&2
    exit 2
fi
method=${methods[task / runs]}
run=$((task % runs))
# Results do not depend on the thread count: use the CPUs Slurm gave the task.
exec "$neatm" run "$spec" "$@" --only "$method:$run" --resume --out "$out" \
    --threads "${SLURM_CPUS_PER_TASK:-1}"
