#!/usr/bin/env bash
# Quick start: set up what is missing, build, and run the main job on a small default:
# specs/quick.spec, a small version of the paper's experiment (two and a half minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
build/cli/neatm run specs/quick.spec "$@"
