#!/usr/bin/env bash
# Submit a spec's runs to Slurm: an array of one task per (method, run), each
# `neatm run SPEC --only METHOD:RUN --resume --out DIR`, then `neatm summarize DIR` once every
# task has succeeded (afterok; cancelled if one fails: fix it and submit again, --resume goes
# on). Prints the two job ids.
#
#   scripts/slurm/submit.sh SPEC DIR [--set KEY=VALUE]... [-- SBATCH_OPTION...]
#
# e.g. scripts/slurm/submit.sh specs/table2_env1.spec results/env1 -- --partition=long
# NEATM names the neatm to run (default: neatm on PATH). DIR must be on a filesystem every node
# shares. NEATM_PLUGINS (a task's plugins, FILE:FILE...) goes to every job with its paths made
# absolute, as NEATM does (sbatch passes the environment on unless told --export=NONE).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage="usage: $0 SPEC DIR [--set KEY=VALUE]... [-- SBATCH_OPTION...]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
spec=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
sets=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    [ "$1" = "--set" ] && [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
    sets+=("$1" "$2")
    shift 2
done
[ $# -eq 0 ] || shift # the --
neatm=$(command -v "${NEATM:-neatm}") || { echo "submit: no neatm on PATH (set NEATM)" >&2; exit 2; }
export NEATM=$neatm
if [ -n "${NEATM_PLUGINS:-}" ]; then
    plugins=()
    IFS=: read -ra listed <<<"$NEATM_PLUGINS"
    for p in "${listed[@]}"; do
        [ -z "$p" ] && continue
        plugins+=("$(realpath -e "$p")") || { echo "submit: no plugin $p (NEATM_PLUGINS)" >&2; exit 2; }
    done
    NEATM_PLUGINS=$(IFS=:; echo "${plugins[*]}")
    export NEATM_PLUGINS
fi

# The spec is checked here, not in every task; its methods and runs size the array.
resolved=$("$neatm" show "$spec" "${sets[@]}")
methods=$(sed -n 's/^methods: \[\(.*\)\]$/\1/p' <<<"$resolved" | tr -d , | wc -w)
runs=$(sed -n 's/^runs: \([0-9]*\)$/\1/p' <<<"$resolved")
mkdir -p "$out"

array=$(sbatch --parsable --array="0-$((methods * runs - 1))" "$@" \
    "$here/neatm-array.sbatch" "$spec" "$out" "${sets[@]}")
array=${array%%;*} # --parsable prints JOBID[;CLUSTER]
summary=$(sbatch --parsable --job-name=neatm-summarize --dependency="afterok:$array" \
    --kill-on-invalid-dep=yes "$@" --wrap "$(printf '%q summarize %q' "$neatm" "$out")")
summary=${summary%%;*}
echo "array $array: $((methods * runs)) tasks; summary $summary runs after them"
