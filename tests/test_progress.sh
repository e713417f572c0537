#!/usr/bin/env bash
# neatm run's progress: a line per generation in a log (stderr not a terminal), the live line
# on a terminal, the table at the end; and Ctrl-C with checkpoints only when stopped.
set -u
neatm=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"
use_project_python "$src"

xor=(run "$src/specs/xor.spec" --runs 2 --generations 4 --set stop_when_solved=false)
"$neatm" "${xor[@]}" --out "$tmp/xor" 2>"$tmp/xor.log" >/dev/null
num='[0-9][0-9.e+-]*'
line="^neat/run-0[01] gen [1-4]/4: best $num, mean $num, species [0-9]*, hidden [0-9]* (mean $num), sensors -, $num s/gen, left <= [0-9:]*\$"
check "a log has one line per generation with every field" \
    test "$(grep -c "$line" "$tmp/xor.log")" -eq 8
check "... and the line that closes each run" \
    test "$(grep -c '^neat/run-0[01] (of 2): 4 generations, best fitness' "$tmp/xor.log")" -eq 2

# The line's numbers are the generation's row of generations.csv.
same_as_csv() { # LOG RUN_DIR RUN
    python3 - "$@" <<'PY'
import csv, re, sys
log, run_dir, run = sys.argv[1:]
rows = list(csv.DictReader(open(run_dir + '/generations.csv')))
pat = re.compile(r'^%s gen (\d+)/\d+: best (\S+), mean (\S+), species (\d+), hidden (\d+) '
                 r'\(mean (\S+)\), sensors (\S+), ' % re.escape(run))
seen, best = 0, float('-inf')
for text in open(log):
    m = pat.match(text)
    if not m:
        continue
    g, b, mean, species, hidden, mean_hidden, sensors = m.groups()
    row = rows[int(g) - 1]
    best = max(best, float(row['best_fitness']))  # the run's best so far
    assert abs(float(b) - best) <= 1e-5 * max(1, abs(best)), (text, best)
    assert abs(float(mean) - float(row['mean_fitness'])) <= 1e-5 * max(1, float(mean)), text
    assert int(species) == int(row['species']), text
    assert int(hidden) == int(float(row['best_hidden_nodes'])), text
    assert abs(float(mean_hidden) - float(row['mean_hidden_nodes'])) <= 0.006, text
    if sensors != '-':
        want = int(float(row['best_ir_sensors'])) + int(float(row['best_ultrasonic_sensors']))
        assert int(sensors) == want, (text, want)
    seen += 1
assert seen == len(rows), (seen, len(rows))
PY
}
check "each line says what generations.csv says" same_as_csv "$tmp/xor.log" "$tmp/xor/neat/run-01" neat/run-01
check "at the end, a table of each method's runs" bash -c \
    "grep -q '^method  *runs  *solved  *best: min  *median  *max  *mean gens' '$tmp/xor.log' &&
     grep -Eq '^neat +2 +0 +$num +$num +$num +4.0$' '$tmp/xor.log'"
check "--quiet says nothing" bash -c \
    "'$neatm' ${xor[*]} --out '$tmp/quiet' --quiet 2>&1 >/dev/null | { ! grep .; }"

# A body: NEAT's fixed six sensors, NEAT-M's evolving count.
gathering=(run "$src/specs/table2_env1.spec" --runs 1 --generations 2 --set neat.population=6
           --set epochs=1 --set sim.steps=100)
"$neatm" "${gathering[@]}" --out "$tmp/gathering" 2>"$tmp/gathering.log" >/dev/null
check "NEAT's best has the fixed body's 5 sensors" \
    test "$(grep -c '^neat/run-00 gen [12]/2: .*, sensors 5, ' "$tmp/gathering.log")" -eq 2
check "NEAT-M's lines say what its generations.csv says" \
    same_as_csv "$tmp/gathering.log" "$tmp/gathering/neatm/run-00" neatm/run-00
check "both methods in the table" bash -c \
    "grep -q '^neatm  *1 ' '$tmp/gathering.log' && grep -q '^neat  *1 ' '$tmp/gathering.log'"

# On a terminal: the live line, with the mean and the time left.
if command -v script >/dev/null; then
    live() {
        script -qec "'$neatm' ${xor[*]} --out '$tmp/tty'" /dev/null >"$tmp/tty.log" </dev/null
        grep -q "neat/run-01 (of 2)  gen 4/4  best $num  mean $num  left <= 0:" "$tmp/tty.log" &&
            ! grep -q ' s/gen, ' "$tmp/tty.log"
    }
    check "a terminal gets the live line with the mean and the time left" live
fi

# Ctrl-C with checkpoints only when stopped (checkpoint_generations 0): the stop still leaves
# one, and --resume ends as an uninterrupted run.
long=(run "$src/specs/xor.spec" --runs 1 --generations 800 --set stop_when_solved=false
      --set checkpoint_generations=0)
interrupted_without_interval() {
    "$neatm" "${long[@]}" --out "$tmp/sig" 2>"$tmp/sig.log" &
    local pid=$!
    for _ in $(seq 400); do # until its log shows a generation, at most 20 s
        grep -q ' gen ' "$tmp/sig.log" && break
        sleep 0.05
    done
    kill -INT "$pid"
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 130 ] || { echo "exit $rc after Ctrl-C, wanted 130"; return 1; }
    ls "$tmp/sig"/neat/run-*/checkpoint >/dev/null || { echo "no checkpoint"; return 1; }
    "$neatm" "${long[@]}" --out "$tmp/sig" --resume --quiet
}
check "Ctrl-C without a checkpoint interval leaves a checkpoint" interrupted_without_interval
check "uninterrupted" "$neatm" "${long[@]}" --out "$tmp/whole" --quiet
check "the resumed run equals the uninterrupted one" python3 -c "
import json
def records(d):
    s = json.load(open(d + '/summary.json'))
    for r in s['records']:
        r.pop('ms_per_generation')
    return s['records']
assert records('$tmp/sig') == records('$tmp/whole')
"

finish
