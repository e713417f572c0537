#!/usr/bin/env bash
# The Python package's pytest suite (python/tests) against this build's libneatm and neatm.
set -u
lib=$1
neatm=$2
src=$3
generated_include=$4 # the build's generated headers (neatm/version.h), for the layout test
. "$(dirname "$0")/lib.sh"
use_project_python "$src" numpy pytest
export NEATM_LIB=$lib NEATM_EXE=$neatm NEATM_BUILD_INCLUDE=$generated_include
export PYTHONDONTWRITEBYTECODE=1
python3 -m pytest -q -p no:cacheprovider "$src/python/tests" 2>&1 | tee "${TMPDIR:-/tmp}/neatm-pytest.$$"
rc=${PIPESTATUS[0]}
# pytest's tally in the form test.sh adds up.
tail -n 1 "${TMPDIR:-/tmp}/neatm-pytest.$$" | awk '{
    for (i = 1; i < NF; i++) { if ($(i + 1) ~ /^passed/) p = $i; if ($(i + 1) ~ /^(failed|errors?)/) f += $i }
    printf "python: %d passed, %d failed\n", p, f }'
rm -f "${TMPDIR:-/tmp}/neatm-pytest.$$"
exit "$rc"
