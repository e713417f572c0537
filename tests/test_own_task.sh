#!/usr/bin/env bash
# examples/own_task.c: a task defined outside the library through its public API, run with
# the whole harness: its spec section, a crash and --resume, the results folder, summarize,
# replay. Usage: test_own_task.sh OWN_TASK_EXE SOURCE_ROOT
set -u
exe=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/lib.sh"
use_project_python "$root"
spec=$(cd "$root" && pwd)/examples/own_task.spec
runs=(neat/run-00 neat/run-01)

check "a whole run" "$exe" run "$spec" "$tmp/whole"
check "its generations.csv has the task's own columns" \
    grep -q "^generation,.*,best_cases_right,mean_score,evaluations," "$tmp/whole/neat/run-00/generations.csv"
check "its resolved spec has the task's section" \
    grep -qx "  bits: 3" "$tmp/whole/spec.resolved.yaml"

# A crash (SIGKILL) after generation 5 of the first run, then --resume.
{ (exec "$exe" run "$spec" "$tmp/crashed" --crash-after 5 >"$tmp/crash.out" 2>&1); } 2>/dev/null
check "the crash killed the run" test $? -eq 137
check "it left a checkpoint and no record" \
    bash -c "test -f '$tmp/crashed/neat/run-00/checkpoint' && ! test -e '$tmp/crashed/neat/run-00/run.txt'"
check "--resume finishes it" bash -c "'$exe' run '$spec' '$tmp/crashed' --resume >'$tmp/resume.out'"
check "--resume went on from generation 5" grep -q "^neat/run-00 generation 5 " "$tmp/resume.out"
check "--resume did not start over" bash -c "! grep -q '^neat/run-00 generation [0-4] ' '$tmp/resume.out'"
for r in "${runs[@]}"; do
    # Columns 1-19: all but generation_seconds and wall_seconds.
    check "$r: resumed rows equal the whole run's (timing aside)" bash -c \
        "cmp <(cut -d, -f1-19 '$tmp/whole/$r/generations.csv') <(cut -d, -f1-19 '$tmp/crashed/$r/generations.csv')"
    check "$r: resumed champion equals the whole run's" \
        cmp "$tmp/whole/$r/champion.genome" "$tmp/crashed/$r/champion.genome"
done

rm -f "$tmp/crashed/summary.json"
check "summarize rebuilds the summary" "$exe" summarize "$tmp/crashed"
check "the summary names the task and has its field and both runs" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['task'] == 'majority', s['task']
assert s['majority_bits'] == 3
assert s['runs'] == 2 and len(s['records']) == 2
" "$tmp/crashed/summary.json"
check "a champion replays to its recorded fitness" bash -c \
    "'$exe' replay '$tmp/crashed/neat/run-00/champion.genome' >'$tmp/replay.out'"
check "the replay says so" grep -q "recorded fitness .*: the same" "$tmp/replay.out"

# The task's keys are checked like the library's.
printf 'include: %s\nmajority:\n  bits: 10\n' "$spec" >"$tmp/bad.spec"
check "a key out of its range is refused at its place" exits_saying 2 "bad.spec:3:9: majority.bits = 10 is out of range: must be in \[1, 9\]" \
    "$exe" run "$tmp/bad.spec" "$tmp/bad"
printf 'include: %s\nmajority:\n  bitz: 4\n' "$spec" >"$tmp/typo.spec"
check "a misspelt key gets a suggestion" exits_saying 2 "did you mean 'majority.bits'" \
    "$exe" run "$tmp/typo.spec" "$tmp/bad"
check "no results folder for a bad spec" test ! -e "$tmp/bad"
finish
