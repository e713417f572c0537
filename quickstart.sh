#!/usr/bin/env bash
# Quick start: set up what is missing, build, and run the main job on a small default:
# specs/quick.spec, a small version of the paper's experiment (about three minutes on 2 cores).
# Run again, it goes on where it stopped (after a Ctrl-C) and redoes no finished run: neatm run
# refuses a folder that holds results without --resume; --force (given here) starts over.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
mode=(--resume)
for arg in "$@"; do
    [ "$arg" != --force ] || mode=()
done
build/cli/neatm run specs/quick.spec "${mode[@]}" "$@"
