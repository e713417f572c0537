#!/usr/bin/env bash
# `meson install` into a scratch prefix, then build the example against it with pkg-config,
# the way another C tool would, and run it.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
meson setup "$stage/build" --prefix="$stage/prefix" --buildtype=release -Dtests=false >/dev/null
meson install -C "$stage/build" >/dev/null
pcdir=$(dirname "$(find "$stage/prefix" -name neatm.pc | head -n 1)")
export PKG_CONFIG_PATH=$pcdir
cc -std=c99 -Wall -Werror examples/xor_api.c $(pkg-config --cflags --libs neatm) -lm \
    -o "$stage/xor_api"
libdir=$(pkg-config --variable=libdir neatm)
LD_LIBRARY_PATH=$libdir "$stage/xor_api" | grep -q "solved in generation"
# A task of its own, against the installed headers and library alone.
cc -std=c99 -Wall -Werror examples/own_task.c $(pkg-config --cflags --libs neatm) -lm \
    -o "$stage/own_task"
LD_LIBRARY_PATH=$libdir "$stage/own_task" run examples/own_task.spec "$stage/own" >/dev/null
grep -q '"task": "majority"' "$stage/own/summary.json"
test -x "$stage/prefix/bin/neatm"
test -f "$stage/prefix/include/neatm/neatm.h"
echo "install: 2 passed, 0 failed"
