#!/usr/bin/env bash
# Never lose a result: `neatm run` into a folder that holds results refuses unless --resume
# (go on) or --force (start over); --only runs sharing a folder are judged by their own run
# folder.
set -u
neatm=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"

xor() { "$neatm" run "$src/specs/xor.spec" --generations 2 --quiet --set stop_when_solved=false "$@"; }
# Every file under a folder with its checksum: equal listings, nothing written.
tree_of() { (cd "$1" && find . -type f ! -name .neatm-lock -exec md5sum {} + | sort -k 2); }

d=$tmp/results
check "a first run into a new folder" xor --runs 3 --out "$d"
tree_of "$d" >"$tmp/before"
check "a run into a folder with results is refused (exit 2), saying what to do" \
    exits_saying 2 "already holds results ($d/.*): --resume goes on from them, --force deletes" \
    xor --runs 3 --out "$d"
check "the refused run wrote nothing" bash -c "diff <(cd '$d' && find . -type f ! -name .neatm-lock -exec md5sum {} + | sort -k 2) '$tmp/before'"
check "--resume goes on (here: all finished)" xor --runs 3 --out "$d" --resume
check "--resume and --force together are refused" exits_saying 2 "not both" \
    xor --out "$d" --resume --force

# --force starts over: the earlier, larger run's folders go; what is not neatm's stays.
echo mine >"$d/notes.txt"
echo mine >"$d/neat/run-02/mine.txt"
check "--force starts over with fewer runs" xor --runs 1 --seed 5 --out "$d" --force
check "--force removed the leftover run folder of the larger run" test ! -e "$d/neat/run-01"
check "--force kept a file that is not neatm's, and its folder" \
    bash -c "test -f '$d/notes.txt' && test -f '$d/neat/run-02/mine.txt' && test ! -e '$d/neat/run-02/run.txt'"
check "the new results are the new run's" bash -c \
    "grep -q '\"runs\": 1' '$d/summary.json' && grep -qx 'seed: 5' '$d/spec.resolved.yaml'"

# --only runs share a folder (a Slurm array): another run's results are not this run's.
o=$tmp/array
check "--only neat:0 into a new folder" xor --runs 2 --out "$o" --only neat:0
check "--only neat:1 beside it runs" xor --runs 2 --out "$o" --only neat:1
tree_of "$o" >"$tmp/array-before"
check "--only neat:0 again is refused, naming its run folder" \
    exits_saying 2 "$o/neat/run-00 already holds results" xor --runs 2 --out "$o" --only neat:0
check "--only neat:0 --force starts that run over" xor --runs 2 --out "$o" --only neat:0 --force
check "... and leaves the other run's files as they were" bash -c \
    "diff <(grep run-01 '$tmp/array-before') <(cd '$o' && find . -type f ! -name .neatm-lock -exec md5sum {} + | sort -k 2 | grep run-01)"
check "a whole-spec run into the array's folder is refused" exits_with 2 xor --runs 2 --out "$o"

finish
