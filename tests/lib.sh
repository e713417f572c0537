# Shared by the test scripts: `check NAME COMMAND...` runs a check and counts it; `finish`
# prints the tally and fails if any check did. Expects $tmp to be a scratch folder.
passed=0
failed=0

check() {
    local name=$1
    shift
    if "$@" >"$tmp/out" 2>"$tmp/err"; then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
        echo "FAIL: $name"
        sed 's/^/  out: /' "$tmp/out" | head -20
        sed 's/^/  err: /' "$tmp/err" | head -20
    fi
}

# exits_with CODE COMMAND...: the command must exit with CODE.
exits_with() {
    local want=$1
    shift
    "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    [ "$got" -eq "$want" ] || { echo "exit $got, wanted $want: $*" >&2; return 1; }
}

# exits_saying CODE PATTERN COMMAND...: the command must exit with CODE and say PATTERN (a
# grep pattern) on stderr.
exits_saying() {
    local want=$1 pattern=$2
    shift 2
    "$@" >"$tmp/said.out" 2>"$tmp/said.err"
    local got=$?
    [ "$got" -eq "$want" ] || { echo "exit $got, wanted $want: $*" >&2; cat "$tmp/said.err" >&2; return 1; }
    grep -q -- "$pattern" "$tmp/said.err" || {
        echo "stderr does not say '$pattern': $*" >&2
        cat "$tmp/said.err" >&2
        return 1
    }
}

finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

# skip REASON: the suite cannot run here. meson counts exit 77 as skipped; with NEATM_NO_SKIP=1
# (CI's .ci/run sets it) a skip is a failure instead, so no suite can quietly not run.
skip() {
    echo "skipped: $*"
    if [ "${NEATM_NO_SKIP:-0}" = 1 ]; then
        echo "NEATM_NO_SKIP=1: failing instead"
        exit 1
    fi
    exit 77
}

# use_project_python SRC [MODULE...]: every `python3` below, in bash -c strings too, and the
# Python `neatm report` starts, is the project's own: $NEATM_PYTHON, else the .venv that
# scripts/setup.sh made in SRC; never whatever python3 comes first on PATH (on a fresh machine
# that may be a pyenv Python without numpy). Skips when it is missing or lacks a MODULE.
use_project_python() {
    local src=$1
    shift
    project_python=${NEATM_PYTHON:-$src/.venv/bin/python3}
    [ -x "$project_python" ] || skip "no project Python at $project_python: run scripts/setup.sh"
    if [ $# -gt 0 ]; then
        local imports
        imports=$(IFS=,; echo "$*")
        "$project_python" -c "import $imports" 2>/dev/null ||
            skip "$project_python lacks one of $imports: run scripts/setup.sh"
    fi
    export project_python NEATM_PYTHON=$project_python
    python3() { command "$project_python" "$@"; }
    export -f python3
}
