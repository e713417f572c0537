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
