#!/usr/bin/env bash
# scripts/slurm on a real single-node Slurm: start munged, slurmctld and slurmd on this
# machine from a slurm.conf made here (private ports, sockets and state, nothing of the
# system's touched), submit the array of a tiny two-method, three-run spec with submit.sh,
# wait, and compare the folder with a single-machine `neatm run` of the same spec: the same
# files, the same contents timing aside. Needs root and Debian's slurm-wlm and munge (.ci/run
# installs them); skipped otherwise, and when the daemons do not start.
set -u
neatm=$1
src=$2
. "$(dirname "$0")/lib.sh" # skip: CI's NEATM_NO_SKIP=1 makes it a failure
use_project_python "$src"
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmd (run as root, e.g. in CI)"
for daemon in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$daemon" >/dev/null ||
        skip "no $daemon: apt-get install slurm-wlm munge (.ci/run does)"
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-slurm-XXXXXX")
chmod 755 "$tmp" # munged checks that no one else can write where its socket and key are
daemons=()
stop_daemons() {
    for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null; done
    for pid in "${daemons[@]}"; do
        # A watchdog: a daemon that ignores TERM for a minute is killed.
        for _ in $(seq 60); do kill -0 "$pid" 2>/dev/null || break; sleep 1; done
        kill -KILL "$pid" 2>/dev/null
    done
    rm -rf "$tmp"
}
trap stop_daemons EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM

# wait_for WHAT SECONDS COMMAND...: until the command succeeds, checking once a second; the
# seconds are a watchdog against a hang, not a timing.
wait_for() {
    local what=$1 seconds=$2
    shift 2
    for _ in $(seq "$seconds"); do
        "$@" >/dev/null 2>&1 && return 0
        sleep 1
    done
    echo "gave up waiting $seconds s for $what" >&2
    return 1
}

# munge: a fresh key and a socket of our own.
mkdir -m 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge/munge.key"
munged --foreground --force --socket="$tmp/munge/socket" --key-file="$tmp/munge/munge.key" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/seed" \
    --log-file="$tmp/munge/munged.log" >"$tmp/munge/out" 2>&1 &
daemons+=($!)
wait_for munged 60 test -S "$tmp/munge/socket" ||
    { cat "$tmp/munge/out" "$tmp/munge/munged.log" 2>/dev/null; skip "munged did not start"; }

# Slurm: one node, this machine, 2 CPUs, no accounting; ports picked from our PID so that two
# copies of the test do not meet.
host=$(hostname -s)
port=$((20000 + ($$ % 10000) * 2))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/logs"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF2
ClusterName=neatmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=3600
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF2
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/slurmd.out" 2>&1 &
daemons+=($!)
node_idle() { sinfo -h -n "$host" -o %t | grep -q '^idle'; }
if ! wait_for "an idle node" 120 node_idle; then
    tail -n 20 "$tmp"/slurmctld.out "$tmp"/slurmctld.log "$tmp"/slurmd.out "$tmp"/slurmd.log 2>/dev/null
    skip "slurmctld and slurmd did not start (logs above)"
fi

# A tiny two-method, three-run spec (six array tasks) whose runs differ: a fast d_max, so
# that teams gather something in 150 steps.
cat >"$tmp/tiny.spec" <<EOF2
include: $src/specs/table1.spec
runs: 3
generations: 3
epochs: 1
sim:
  steps: 150
  max_step: 0.013
  small_blocks: 6
  medium_blocks: 2
  large_blocks: 0
neat:
  population: 8
EOF2

# submit NEATM ARGS...: submit.sh with that neatm and the test's log folder; sets $jobs to
# "ARRAY_ID SUMMARY_ID".
jobs=
submit() {
    NEATM=$1 "$src/scripts/slurm/submit.sh" "${@:2}" -- --output="$tmp/logs/%x-%A_%a.out" >"$tmp/submitted" || return 1
    cat "$tmp/submitted"
    jobs=$(sed -n 's/^array \([0-9]*\): 6 tasks; summary \([0-9]*\) runs after them$/\1 \2/p' "$tmp/submitted")
    [ -n "$jobs" ] || { echo "submit.sh did not say it submitted six tasks and a summary"; return 1; }
}
queue_empty() { [ -z "$(squeue -h -j "${jobs/ /,}")" ]; }
# jobs_ended SUMMARY_STATE N: N array tasks completed with exit 0, the summary job in that state.
jobs_ended() {
    local summary_state=$1 completed=$2 id
    for id in $jobs; do scontrol -o show job "$id"; done >"$tmp/jobs"
    local tasks summary
    tasks=$(grep -v 'JobName=neatm-summarize' "$tmp/jobs" | grep -c 'JobState=COMPLETED .*ExitCode=0:0')
    summary=$(grep 'JobName=neatm-summarize' "$tmp/jobs" | grep -o 'JobState=[A-Z]*')
    [ "$tasks" -eq "$completed" ] && [ "$summary" = "JobState=$summary_state" ] ||
        { echo "$tasks tasks completed, summary $summary"; cat "$tmp/jobs" "$tmp"/logs/*; return 1; }
}

# Refused before anything is submitted: a bad spec, a task outside the array.
printf 'runs: -1\n' >"$tmp/bad.spec"
check "submit.sh refuses a bad spec, naming it" exits_saying 2 "bad.spec:1:7" \
    env NEATM="$neatm" "$src/scripts/slurm/submit.sh" "$tmp/bad.spec" "$tmp/bad"
check "and submits nothing" bash -c "[ -z \"\$(squeue -h)\" ]"
check "a task beyond the spec's runs is refused" exits_saying 2 "task 6 is beyond the spec's 6" \
    env NEATM="$neatm" SLURM_ARRAY_TASK_ID=6 "$src/scripts/slurm/neatm-array.sbatch" \
    "$tmp/tiny.spec" "$tmp/x"

# One task fails (neat:1, through a neatm that refuses it): the summary is cancelled, not run
# on five runs.
cat >"$tmp/failing-neatm" <<EOF2
#!/bin/sh
case "\$*" in *"--only neat:1 "*) echo "failing on purpose" >&2; exit 1 ;; esac
exec "$neatm" "\$@"
EOF2
chmod +x "$tmp/failing-neatm"
check "submit.sh submits the array and its summary" \
    submit "$tmp/failing-neatm" "$tmp/tiny.spec" "$tmp/cluster"
check "the jobs end (watchdog: 30 minutes)" wait_for "the jobs" 1800 queue_empty
check "with a task failed, the summary job is cancelled" jobs_ended CANCELLED 5
check "and summary.json is not written" test ! -e "$tmp/cluster/summary.json"

# The same command again, with a neatm that works: the finished runs are skipped.
stat -c '%n %i' "$tmp"/cluster/*/run-*/run.txt >"$tmp/inodes"
check "submitted again" submit "$neatm" "$tmp/tiny.spec" "$tmp/cluster"
check "the jobs finish (watchdog: 30 minutes)" wait_for "the jobs" 1800 queue_empty
check "all six tasks and the summary completed, exit 0" jobs_ended COMPLETED 6
check "the summary job wrote summary.json" test -s "$tmp/cluster/summary.json"
check "the second array left the five finished runs alone (the same files)" bash -c \
    "cmp '$tmp/inodes' <(stat -c '%n %i' '$tmp'/cluster/*/run-*/run.txt | grep -v neat/run-01)"

check "the same spec on one machine" "$neatm" run "$tmp/tiny.spec" --threads 1 --quiet \
    --out "$tmp/single"
check "the folders hold the same files, the same contents timing aside" \
    python3 "$src/tests/same_results.py" "$tmp/single" "$tmp/cluster"
# The comparison can fail: one generation's best fitness changed in one file.
differs_when_changed() {
    cp -r "$tmp/cluster" "$tmp/changed"
    sed -i '2s/^\([0-9]*\),/\1,1/' "$tmp/changed/neat/run-01/generations.csv"
    ! python3 "$src/tests/same_results.py" "$tmp/single" "$tmp/changed"
}
check "the comparison sees a changed best fitness" differs_when_changed

finish
