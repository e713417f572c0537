#!/usr/bin/env bash
# Quick start: set up what is missing, build, and run the main job on a small default.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
build/cli/neatm run specs/xor.spec --runs 20 "$@"
