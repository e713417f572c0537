#!/usr/bin/env bash
# `meson install` into a scratch prefix, then build the example against it with pkg-config,
# the way another C tool would, and run it.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
trap 'echo "install: check failed at line $LINENO: $BASH_COMMAND" >&2' ERR
# The project's Python (scripts/setup.sh's .venv, made from Debian's python3), not whichever
# python3 comes first on PATH.
python=${NEATM_PYTHON:-$PWD/.venv/bin/python3}
# A user's machine without Check: pkg-config sees libyaml alone. -Dtests=auto (the default)
# must still build and install the library and neatm, and say that the tests are skipped.
mkdir "$stage/pkgconfig"
cp "$(pkg-config --variable=pcfiledir yaml-0.1)/yaml-0.1.pc" "$stage/pkgconfig/"
PKG_CONFIG_LIBDIR=$stage/pkgconfig meson setup "$stage/build" --prefix="$stage/prefix" \
    --buildtype=release >"$stage/setup.log"
grep -q "Check not found.*unit tests are skipped" "$stage/setup.log"
# Users' builds: warnings are not errors (build/, the tests' build, has -Dwerror=true).
option_value() { meson introspect "$1" --buildoptions | "$python" -c \
    "import json, sys; print([o['value'] for o in json.load(sys.stdin) if o['name'] == '$2'][0])"; }
[ "$(option_value "$stage/build" werror)" = False ]
[ "$(option_value build werror)" = True ]
meson install -C "$stage/build" >/dev/null
# The installed command starts with nothing set: its RUNPATH finds the library beside it.
env -u LD_LIBRARY_PATH "$stage/prefix/bin/neatm" --version | grep -q '^neatm '
readelf -d "$stage/prefix/bin/neatm" | grep -q 'RUNPATH.*\$ORIGIN/\.\./'
pcdir=$(dirname "$(find "$stage/prefix" -name neatm.pc | head -n 1)")
export PKG_CONFIG_PATH=$pcdir
cc -std=c99 -Wall -Werror examples/xor_api.c $(pkg-config --cflags --libs neatm) -lm \
    -o "$stage/xor_api"
export LD_LIBRARY_PATH=$(pkg-config --variable=libdir neatm)
"$stage/xor_api" | grep -q "solved in generation"
# A task of its own, against the installed headers and library alone.
cc -std=c99 -Wall -Werror examples/own_task_program.c examples/own_task.c \
    $(pkg-config --cflags --libs neatm) -lm -o "$stage/own_task"
"$stage/own_task" run examples/own_task.spec "$stage/own" >/dev/null
grep -q '"task": "majority"' "$stage/own/summary.json"
# The same task as a plugin of the installed neatm.
cc -std=c99 -Wall -Werror -shared -fPIC examples/own_task.c $(pkg-config --cflags --libs neatm) \
    -lm -o "$stage/own_task.so"
rm "$stage/own/summary.json"
env -u LD_LIBRARY_PATH "$stage/prefix/bin/neatm" summarize "$stage/own" --plugin "$stage/own_task.so" >/dev/null
grep -q '"task": "majority"' "$stage/own/summary.json"
test -x "$stage/prefix/bin/neatm"
test -f "$stage/prefix/include/neatm/neatm.h"
# The Python package as a user installs it: `pip install .` from the repository root
# (meson-python downloaded into pip's isolated build environment compiles libneatm into the
# wheel) into a venv (numpy from the system: the venv's base is .venv's, Debian's python3 with
# python3-numpy), then run from elsewhere with no NEATM_LIB: it loads the library inside it.
# pip leaves nothing in the tree (meson-python builds in a temporary folder).
"$python" -m venv --system-site-packages "$stage/venv"
before=$(git status --porcelain --ignored)
"$stage/venv/bin/python" -m pip install -q "$PWD" 2>&1 | grep -v "^WARNING: Running pip as" || true
[ "$(git status --porcelain --ignored)" = "$before" ]
(cd "$stage" && env -u NEATM_LIB -u PYTHONPATH "$stage/venv/bin/python" - "$OLDPWD/specs/xor.spec" <<'EOF2'
import os
import sys
import neatm
assert "site-packages" in neatm.__file__, neatm.__file__
assert neatm.LIBRARY == os.path.join(os.path.dirname(neatm.__file__), "libneatm.so"), neatm.LIBRARY
spec = neatm.load_spec(sys.argv[1], ["runs=1"])
assert neatm.evolve(spec, lambda net, g, t: 1.0 + net.activate([0.0, 1.0])[0]).evaluations > 0
EOF2
)
# A spec anywhere may include the installed specs by name: includes look beside the spec, then
# in PREFIX/share/neatm/specs.
mkdir "$stage/mine"
printf 'include: table2_env3.spec\nruns: 2\n' >"$stage/mine/my.spec"
"$stage/prefix/bin/neatm" show "$stage/mine/my.spec" | grep -qx '  small_blocks: 10'
# The man pages: the commands, and every spec key.
man -l "$stage/prefix/share/man/man1/neatm.1" 2>/dev/null | grep -q -- "--only METHOD:RUN"
man -l "$stage/prefix/share/man/man5/neatm-spec.5" 2>/dev/null | grep -q "neat.population"
# One version, meson.build's, in the installed header and in `neatm --version`.
version=$(meson introspect "$stage/build" --projectinfo | "$python" -c \
    "import json, sys; print(json.load(sys.stdin)['version'])")
grep -q "#define NEATM_VERSION \"$version\"" "$stage/prefix/include/neatm/version.h"
[ "$("$stage/prefix/bin/neatm" --version)" = "neatm $version" ]
grep -qx "version: \"$version\"" CITATION.cff
# Outside the repository: the installed specs run, and `neatm report` uses the installed
# analysis scripts (the report names the folder it ran them from).
share=$stage/prefix/share/neatm
neatm=$stage/prefix/bin/neatm
mkdir "$stage/elsewhere"
cd "$stage/elsewhere"
"$neatm" run "$share/specs/xor.spec" --runs 1 --generations 3 --out xor --quiet
test -s xor/summary.json
cat >tiny.spec <<EOF
include: $share/specs/table2_env3.spec
runs: 2
generations: 2
epochs: 1
sim:
  steps: 100
neat:
  population: 6
EOF
"$neatm" run tiny.spec --out tiny --quiet
# (Its Python: NEATM_PYTHON, else the .venv of the source tree it was built from.)
"$neatm" report tiny --out report >/dev/null
test -s report/report.html
grep -qF "analysis scripts in \`$share/analysis\`" report/report.md
# Graphviz (scripts/setup.sh installs it) draws what inspect --dot prints.
"$neatm" inspect tiny/neatm/run-00/champion.genome --dot | dot -Tsvg -o network.svg
grep -q "<svg" network.svg
echo "install: 2 passed, 0 failed"
