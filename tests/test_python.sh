#!/usr/bin/env bash
# The Python package's pytest suite (python/tests) against the package as pip installs it:
# built from the repository root by meson-python (libneatm compiled into it) into a scratch
# folder, and imported from there, never from the source tree's python/. The neatm command
# is this build's.
set -u
lib=$1 # this build's libneatm, for the test that NEATM_LIB overrides the bundled one
neatm=$2
src=$3
generated_include=$4 # the build's generated headers (neatm/version.h), for the layout test
. "$(dirname "$0")/lib.sh"
use_project_python "$src" numpy pytest mesonpy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# meson-python from .venv (scripts/setup.sh installs it from tests/requirements.txt), not a
# download per run; the build folder in tmp, so pip writes nothing into the source tree.
if ! python3 -m pip install -q --no-build-isolation --no-deps --target "$tmp/site" \
    --config-settings=build-dir="$tmp/build" "$src" >"$tmp/pip.log" 2>&1; then
    cat "$tmp/pip.log"
    echo "python: 0 passed, 1 failed"
    exit 1
fi
unset NEATM_LIB
export PYTHONPATH=$tmp/site NEATM_TEST_INSTALLED=$tmp/site NEATM_BUILD_LIB=$lib
export NEATM_EXE=$neatm NEATM_BUILD_INCLUDE=$generated_include PYTHONDONTWRITEBYTECODE=1
# From outside the tree: nothing there can be imported by accident.
cd "$tmp"
python3 -m pytest -q -p no:cacheprovider --rootdir "$src/python" "$src/python/tests" 2>&1 |
    tee "$tmp/pytest.log"
rc=${PIPESTATUS[0]}
# pytest's tally in the form test.sh adds up.
tail -n 1 "$tmp/pytest.log" | awk '{
    for (i = 1; i < NF; i++) { if ($(i + 1) ~ /^passed/) p = $i; if ($(i + 1) ~ /^(failed|errors?)/) f += $i }
    printf "python: %d passed, %d failed\n", p, f }'
exit "$rc"
