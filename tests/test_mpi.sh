#!/usr/bin/env bash
# neatm run --mpi under a real mpirun (Open MPI), oversubscribed on this machine: the results
# folder of -np 1, 2 and 3 is the plain run's, timing aside; a stop on rank 0 stops every rank
# after the same generation and a resume under another rank count goes on exactly; bad rank
# counts, a missing mpirun and a build without MPI are refused in words.
# Usage: test_mpi.sh NEATM SOURCE_ROOT mpi|no-mpi (whether neatm was built with MPI)
set -u
neatm=$1
src=$2
built_with=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
. "$src/tests/lib.sh"

if [ "$built_with" != mpi ]; then
    check "--mpi in a build without MPI says so" exits_saying 2 "built without MPI" \
        "$neatm" run "$src/specs/xor.spec" --mpi --out "$tmp/x"
    finish
    exit
fi
if ! command -v mpirun >/dev/null 2>&1; then
    skip "no mpirun here (Debian: apt-get install openmpi-bin libopenmpi-dev)"
fi
# Oversubscribed (more ranks than cores), and as root where Open MPI asks for it; a watchdog
# against a hang, never a time limit on the work.
# Under AddressSanitizer, no leak check for the ranks: Open MPI leaves what its components
# allocate in MPI_Init, and unloads them in MPI_Finalize, so LeakSanitizer can name no frame
# to suppress (the other suites check neatm's own leaks; this one runs the same code).
launch=(timeout -k 10 600 env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
        mpirun --oversubscribe)
[ "$(id -u)" -ne 0 ] || launch+=(--allow-run-as-root)

# Two results folders hold the same files, the same bytes but the timing: generations.csv's
# last two columns, run.txt's ms_per_generation and the checksums that cover them, and
# summary.json's ms_per_generation.
same_results() {
    local a=$1 b=$2 f
    diff <(cd "$a" && find . -type f ! -name .neatm-lock | sort) \
         <(cd "$b" && find . -type f ! -name .neatm-lock | sort) || return 1
    for f in $(cd "$a" && find . -type f ! -name .neatm-lock); do
        case $f in
        */generations.csv)
            cmp <(sed -E 's/,[^,]*,[^,]*$//' "$a/$f") <(sed -E 's/,[^,]*,[^,]*$//' "$b/$f") ;;
        */run.txt)
            cmp <(grep -Ev '^(ms_per_generation|generations.csv|checksum) ' "$a/$f") \
                <(grep -Ev '^(ms_per_generation|generations.csv|checksum) ' "$b/$f") ;;
        ./summary.json)
            cmp <(sed -E 's/"ms_per_generation": [^,}]*//' "$a/$f") \
                <(sed -E 's/"ms_per_generation": [^,}]*//' "$b/$f") ;;
        *) cmp "$a/$f" "$b/$f" ;;
        esac || { echo "$f differs"; return 1; }
    done
}

cat >"$tmp/tiny.spec" <<EOF
include: $src/specs/table1.spec
runs: 2
generations: 3
epochs: 2
sim:
  steps: 150
  max_step: 0.013
  small_blocks: 4
  medium_blocks: 2
  large_blocks: 0
neat:
  population: 8
EOF
xor=("$src/specs/xor.spec" --runs 2 --generations 12 --set stop_when_solved=false)
gathering=("$tmp/tiny.spec")
# A heterogeneous team: every rank evaluates the roles' populations in the same order.
team=("$tmp/tiny.spec" --set team.roles=2 --set 'methods=[neatm]')
for name in xor gathering team; do
    declare -n spec=$name
    check "$name: a plain run" "$neatm" run "${spec[@]}" --threads 1 --out "$tmp/$name-plain" --quiet
    for np in 1 2 3; do
        check "$name: mpirun -np $np" "${launch[@]}" -np $np "$neatm" run "${spec[@]}" --mpi \
            --threads 1 --out "$tmp/$name-np$np" --quiet
        check "$name: -np $np writes the plain run's results" same_results "$tmp/$name-plain" "$tmp/$name-np$np"
    done
done
# The folder records the threads: a plain run with as many.
check "xor: a plain run with two threads" "$neatm" run "${xor[@]}" --threads 2 --out "$tmp/xor-plain2" --quiet
check "xor: -np 2 with two threads a rank" "${launch[@]}" -np 2 "$neatm" run "${xor[@]}" --mpi \
    --threads 2 --out "$tmp/xor-threads" --quiet
check "xor: ... the same results" same_results "$tmp/xor-plain2" "$tmp/xor-threads"
differ() { ! same_results "$@" >/dev/null; }
cp -r "$tmp/xor-plain" "$tmp/xor-changed"
sed -i 's/^generations 12$/generations 11/' "$tmp/xor-changed/neat/run-01/run.txt"
check "the comparison sees a one-line difference" differ "$tmp/xor-plain" "$tmp/xor-changed"

# A signal to one rank (Ctrl-C reaches them all) stops every rank after the same generation,
# rank 0 leaving its checkpoint: stopped twice through different ranks and rank counts, then
# resumed with a third, the run ends as the whole plain run.
# Lifetimes of 1500 steps: a generation long enough (about 0.1 s) that the signal, sent when a
# new checkpoint appears, lands well before the run's end even on an idle machine.
long=("$tmp/tiny.spec" --runs 1 --generations 40 --set methods=[neatm] --set sim.steps=1500)
checkpoint=$tmp/long/neatm/run-00/checkpoint
check "a long plain run" "$neatm" run "${long[@]}" --threads 1 --out "$tmp/long-plain" --quiet
# stop_rank RANK NP [--resume]: SIGTERM to RANK once a (new) checkpoint is written.
stop_rank() {
    local rank=$1 np=$2 old new="" launcher child target="" waited=0
    shift 2
    old=$(stat -c %i "$checkpoint" 2>/dev/null)
    "${launch[@]}" -np "$np" "$neatm" run "${long[@]}" --mpi --threads 1 --out "$tmp/long" \
        --quiet "$@" 2>"$tmp/long.err" &
    launcher=$!
    while [ $waited -lt 6000 ]; do # a watchdog of ten minutes
        new=$(stat -c %i "$checkpoint" 2>/dev/null)
        [ -n "$new" ] && [ "$new" != "$old" ] && break
        sleep 0.1
        waited=$((waited + 1))
    done
    for child in $(pgrep -P "$(pgrep -P $launcher -x mpirun)"); do
        tr '\0' '\n' <"/proc/$child/environ" | grep -qx "OMPI_COMM_WORLD_RANK=$rank" && target=$child
    done
    [ -n "$target" ] || { echo "no rank $rank found"; kill $launcher; return 1; }
    kill -TERM "$target"
    wait $launcher
    local rc=$?
    [ $rc -eq 130 ] || { echo "exit $rc, wanted 130"; cat "$tmp/long.err"; return 1; }
    grep -q "interrupted; checkpoints are in" "$tmp/long.err" && test -e "$checkpoint"
}
check "SIGTERM to rank 1 of 2 stops every rank (exit 130, a checkpoint)" stop_rank 1 2
check "SIGTERM to rank 0 of 3, resumed, stops every rank" stop_rank 0 3 --resume
check "a resume under mpirun -np 1" "${launch[@]}" -np 1 "$neatm" run "${long[@]}" --mpi \
    --threads 1 --out "$tmp/long" --resume --quiet
check "... ends as the whole plain run" same_results "$tmp/long-plain" "$tmp/long"

# Refusals, each said once (by rank 0), none waiting forever.
check "more ranks than a generation's evaluations are refused" exits_saying 2 \
    "3 MPI ranks for a generation of 2 evaluations (population x trials): at most 2 ranks" \
    "${launch[@]}" -np 3 "$neatm" run "${xor[@]}" --set neat.population=2 --mpi --out "$tmp/few"
check "... said once, nothing written" bash -c "[ \$(grep -c 'at most 2 ranks' '$tmp/said.err') -eq 1 ] &&
    [ ! -e '$tmp/few' ]"
check "--mpi without mpirun is refused, naming mpirun" exits_saying 2 \
    "not started by mpirun: run it as .mpirun -np N neatm run SPEC --mpi." \
    env -u OMPI_COMM_WORLD_SIZE -u PMI_SIZE -u PMIX_RANK "$neatm" run "${xor[@]}" --mpi --out "$tmp/alone"
check "ranks with different arguments are refused" exits_saying 2 \
    "not started with the same arguments" "${launch[@]}" -np 1 "$neatm" run "${xor[@]}" --mpi \
    --seed 1 --out "$tmp/mixed" : -np 1 "$neatm" run "${xor[@]}" --mpi --seed 2 --out "$tmp/mixed"
# A folder in use: rank 0 refuses at once; the others, already evaluating, learn it at their
# first exchange and end with its status.
busy_folder() {
    mkdir -p "$tmp/busy"
    flock "$tmp/busy/.neatm-lock" sleep 600 &
    local holder=$!
    local waited=0
    while flock -n "$tmp/busy/.neatm-lock" true && [ $waited -lt 600 ]; do # until it holds it
        sleep 0.1
        waited=$((waited + 1))
    done
    "${launch[@]}" -np 3 "$neatm" run "${xor[@]}" --mpi --out "$tmp/busy" 2>"$tmp/busy.err"
    local rc=$?
    kill $holder
    [ $rc -eq 3 ] || { echo "exit $rc, wanted 3"; cat "$tmp/busy.err"; return 1; }
    grep -q 'is in use' "$tmp/busy.err"
}
check "a folder in use: rank 0 refuses and every rank ends with its status" busy_folder
finish
