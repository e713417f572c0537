#!/usr/bin/env bash
# The layers, checked in the objects of the static library (nm): the NEAT core calls NEAT-M's
# genes only through its extension hooks (no morph.c <-> mutation.c cycle), and the runner,
# results and checkpoints call no task directly, only the registry's interface.
# Usage: test_layers.sh LIBNEATM.a
set -u
archive=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"

# Symbols an object of the archive defines (text and data), or refers to undefined.
defined() { nm -A --defined-only "$archive" 2>/dev/null | awk -v o="$1" -F'[: ]+' '$2 == o && $4 ~ /^[TDRB]$/ {print $5}' | sort -u; }
undefined() { nm -A -u "$archive" 2>/dev/null | awk -v o="$1" -F'[: ]+' '$2 == o {print $NF}' | sort -u; }

# refers_to_none USER PROVIDER [ALLOWED...]: USER uses no symbol PROVIDER defines but ALLOWED.
refers_to_none() {
    local user=$1 provider=$2
    shift 2
    defined "$provider" >"$tmp/provides"
    [ -s "$tmp/provides" ] || { echo "$provider defines nothing: not in $archive?" >&2; return 1; }
    undefined "$user" | comm -12 - "$tmp/provides" >"$tmp/uses"
    for allowed in "$@"; do grep -vx "$allowed" "$tmp/uses" >"$tmp/kept"; mv "$tmp/kept" "$tmp/uses"; done
    if [ -s "$tmp/uses" ]; then
        echo "$user calls into $provider:" $(cat "$tmp/uses") >&2
        return 1
    fi
}

for core in neat.c.o mutation.c.o genome.c.o network.c.o; do
    # The def's defaults include NEAT-M's operator values (neatm_default_neat_def).
    check "$core knows nothing of NEAT-M's genes" refers_to_none "$core" morph_genes.c.o neatm_default_morph_def
done
for runner in run_experiment.c.o run_results.c.o run_checkpoint.c.o; do
    check "$runner calls no task directly" refers_to_none "$runner" task_gathering.c.o
    check "$runner calls no task directly" refers_to_none "$runner" task_xor.c.o
    check "$runner calls no task directly" refers_to_none "$runner" task_pole.c.o
done
check "morph_genes.c.o is an extension of the core (it uses it)" bash -c "nm -u '$archive' 2>/dev/null | grep -q neat_add_new_link"
finish
