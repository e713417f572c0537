#!/usr/bin/env bash
# The neatm command as a user meets it: help, bad input, a small run, show round trip.
set -u
neatm=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"

check "--help lists the commands" bash -c "'$neatm' --help | grep -q 'run SPEC'"
check "run --help names every option" bash -c \
    "'$neatm' run --help | grep -q -- '--generations' && '$neatm' run --help | grep -q -- '--set KEY=VALUE'"
check "unknown command exits 2" exits_with 2 "$neatm" frobnicate
check "unknown option exits 2 and names it" exits_saying 2 "'--frob'" \
    "$neatm" run "$src/specs/xor.spec" --frob
check "missing spec argument exits 2" exits_with 2 "$neatm" run

printf 'runs: 2\nneat:\n  popluation: 10\n  c1: x\n' >"$tmp/bad.spec"
check "bad spec exits 2" exits_with 2 "$neatm" run "$tmp/bad.spec" --out "$tmp/bad-out"
check "bad spec reports each error at its place" bash -c \
    "'$neatm' validate '$tmp/bad.spec' 2>&1 | grep -q 'bad.spec:3:3: unknown key' &&
     '$neatm' validate '$tmp/bad.spec' 2>&1 | grep -q 'bad.spec:4:7: neat.c1 expects a number'"
check "bad spec writes nothing" test ! -e "$tmp/bad-out"
check "bad --runs value exits 2" exits_with 2 "$neatm" run "$src/specs/xor.spec" --runs x --out "$tmp/x"
check "bad --runs writes nothing" test ! -e "$tmp/x"

check "validate accepts the shipped xor spec" "$neatm" validate "$src/specs/xor.spec"
check "show output validates" bash -c "'$neatm' show '$src/specs/xor.spec' >'$tmp/shown.spec' &&
    '$neatm' validate '$tmp/shown.spec'"
check "show output shows the same" bash -c "'$neatm' show '$tmp/shown.spec' | cmp - '$tmp/shown.spec'"
check "--set reaches show" bash -c "'$neatm' show '$src/specs/xor.spec' --set neat.population=77 |
    grep -q '^  population: 77$'"

check "a small run succeeds" "$neatm" run "$src/specs/xor.spec" --runs 3 --seed 5 --threads 2 \
    --out "$tmp/run"
cp "$tmp/err" "$tmp/run.err"
for f in spec.resolved.yaml summary.json neat/run-00/generations.csv neat/run-02/champion.genome; do
    check "run wrote $f" test -s "$tmp/run/$f"
done
check "no temporary files left" bash -c "! find '$tmp/run' -name '*.tmp.*' | grep -q ."
check "non-tty progress is a line per run" bash -c "[ \$(grep -c '^neat run' '$tmp/run.err') -eq 3 ]"
check "resolved spec validates" "$neatm" validate "$tmp/run/spec.resolved.yaml"
check "summary is JSON with the XOR fields" python3 -c "
import json, sys
d = json.load(open('$tmp/run/summary.json'))
for k in ['runs', 'solved_runs', 'mean_evaluations', 'median_evaluations', 'mean_generations',
          'mean_hidden_nodes', 'ms_per_generation']:
    assert k in d, k
assert d['runs'] == 3 and len(d['records']) == 3
"
check "--quiet prints nothing" bash -c "'$neatm' run '$src/specs/xor.spec' --runs 1 --quiet \
    --out '$tmp/q' 2>&1 | wc -c | grep -qx 0"

check "bench prints the three cases as JSON" python3 -c "
import json, subprocess
out = subprocess.run(['$neatm', 'bench', '--steps', '50', '--seconds', '0', '--threads', '2'],
                     capture_output=True, text=True, check=True).stdout
d = json.loads(out)
for case in ['env1_fixed', 'env1_largest', 'swarm_2000']:
    c = d[case]
    assert c['robot_steps_per_second'] > 0 and c['robot_steps_per_second_all_threads'] > 0, case
    assert c['threads'] == 2, case
assert d['network_activations_per_second'] > 0
"
check "bench refuses a bad flag" exits_with 2 "$neatm" bench --steps zero

# The gathering experiment, tiny: both methods, two runs each.
cat >"$tmp/tiny.spec" <<EOF2
include: $src/specs/table1.spec
runs: 2
generations: 3
epochs: 2
sim:
  steps: 150
  small_blocks: 4
  medium_blocks: 2
  large_blocks: 0
neat:
  population: 8
EOF2
check "tiny gathering run" "$neatm" run "$tmp/tiny.spec" --threads 2 --out "$tmp/g" --quiet
for f in neatm/run-01/champion.genome neat/run-01/generations.csv neatm/run-00/run.txt; do
    check "gathering run wrote $f" test -s "$tmp/g/$f"
done
check "generations.csv has the sensor columns" bash -c \
    "head -1 '$tmp/g/neatm/run-00/generations.csv' | grep -q 'best_ir_sensors,best_ultrasonic_sensors'"
check "summary records the champion's body" python3 -c "
import json
d = json.load(open('$tmp/g/summary.json'))
assert set(d['methods']) == {'neatm', 'neat'}
r = [r for r in d['records'] if r['method'] == 'neat'][0]
assert len(r['champion']['sensors']) == 6, r
assert all(k in r for k in ['best_fitness', 'best_generation', 'final_mean_fitness'])
"
check "replay gives the recorded fitness" bash -c \
    "'$neatm' replay '$tmp/g/neatm/run-01/champion.genome' --spec '$tmp/tiny.spec' | grep -q ': the same$' &&
     '$neatm' replay '$tmp/g/neat/run-00/champion.genome' --spec '$tmp/tiny.spec' | grep -q ': the same$'"
check "replay draws the end of a lifetime" bash -c \
    "'$neatm' replay '$tmp/g/neat/run-00/champion.genome' --spec '$tmp/tiny.spec' --svg '$tmp/end.svg' >/dev/null &&
     grep -q 'class=\"robot\"' '$tmp/end.svg'"
check "inspect describes the body" bash -c "'$neatm' inspect '$tmp/g/neat/run-00/champion.genome' | grep -q 'body: 3 IR and 3 ultrasonic'"
check "inspect --dot is Graphviz" bash -c "'$neatm' inspect '$tmp/g/neatm/run-00/champion.genome' --dot | head -1 | grep -q '^digraph'"
check "inspect --svg draws every sensor" bash -c \
    "'$neatm' inspect '$tmp/g/neat/run-00/champion.genome' --svg '$tmp/body.svg' && [ \$(grep -c 'class=\"cone\"' '$tmp/body.svg') -eq 6 ]"
# Well-formed lines and a right checksum, but a network that does not fit the body: one node
# gene more, the checksum recomputed as the writer does (FNV-1a of everything before it).
with_extra_node() { # GENOME OUT "ID KIND"
    python3 - "$@" <<'EOF2'
import sys
src, out, node = sys.argv[1:4]
body = open(src).read().split('\n')
body = body[:body.index('end') + 1]
at = next(i for i, line in enumerate(body) if line.startswith('nodes '))
n = int(body[at].split()[1])
body[at] = 'nodes %d' % (n + 1)
body.insert(at + 1 + n, node)
text = '\n'.join(body) + '\n'
h = 0xcbf29ce484222325
for b in text.encode():
    h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
open(out, 'w').write(text + 'checksum %016x\n' % h)
EOF2
}
with_extra_node "$tmp/g/neat/run-00/champion.genome" "$tmp/more_inputs.genome" "999999 input"
with_extra_node "$tmp/g/neat/run-00/champion.genome" "$tmp/more_outputs.genome" "999999 output"
check "replay refuses a genome with more inputs than its sensors + 1" bash -c \
    "'$neatm' replay '$tmp/more_inputs.genome' --spec '$tmp/tiny.spec' 2>&1 | grep -q 'needs 7 inputs';
     '$neatm' replay '$tmp/more_inputs.genome' --spec '$tmp/tiny.spec' >/dev/null 2>&1; [ \$? -eq 2 ]"
check "inspect refuses it too" exits_with 2 "$neatm" inspect "$tmp/more_inputs.genome"
check "replay refuses a genome with more outputs than the two motors" bash -c \
    "'$neatm' replay '$tmp/more_outputs.genome' --spec '$tmp/tiny.spec' 2>&1 | grep -q '3 outputs where the task has 2';
     '$neatm' replay '$tmp/more_outputs.genome' --spec '$tmp/tiny.spec' >/dev/null 2>&1; [ \$? -eq 2 ]"
printf 'neatm-genome 1\nfitness 0x0p+0\n' >"$tmp/broken.genome"
check "a truncated genome is refused with its line" exits_saying 2 'broken.genome: line 3' \
    "$neatm" inspect "$tmp/broken.genome"

# The same runs one by one with --only into another folder, then summarize: the same results.
for job in neatm:0 neatm:1 neat:0 neat:1; do
    check "--only $job" "$neatm" run "$tmp/tiny.spec" --only "$job" --threads 1 --out "$tmp/split" --quiet
done
check "summarize rebuilds the summary" "$neatm" summarize "$tmp/split"
check "split runs equal the whole run (timing aside)" python3 -c "
import json
def strip(path):
    d = json.load(open(path))
    for r in d['records']:
        r.pop('ms_per_generation')
    return d['records']
assert strip('$tmp/g/summary.json') == strip('$tmp/split/summary.json')
"
check "split generations.csv equal the whole run's (timing aside)" bash -c \
    "cmp <(cut -d, -f1-19 '$tmp/g/neat/run-00/generations.csv') <(cut -d, -f1-19 '$tmp/split/neat/run-00/generations.csv')"
check "split champions are the same files" cmp "$tmp/g/neatm/run-01/champion.genome" "$tmp/split/neatm/run-01/champion.genome"
check "--only refuses an unknown method" exits_with 2 "$neatm" run "$tmp/tiny.spec" --only foo:0 --out "$tmp/x2"
check "--only refuses a run out of range" exits_with 2 "$neatm" run "$tmp/tiny.spec" --only neat:9 --out "$tmp/x2"

# Ctrl-C: exit 130 with valid checkpoints; --resume ends as an uninterrupted run would.
long=(run "$src/specs/xor.spec" --runs 8 --generations 40 --set stop_when_solved=false --quiet)
interrupt_then_resume() { # SIGNALS: how many Ctrl-C to send
    "$neatm" "${long[@]}" --out "$tmp/sig$1" &
    local pid=$!
    for _ in $(seq 400); do # wait for the first checkpoint, at most 20 s
        ls "$tmp/sig$1"/neat/run-*/checkpoint >/dev/null 2>&1 && break
        sleep 0.05
    done
    for _ in $(seq "$1"); do kill -INT "$pid" 2>/dev/null; sleep 0.02; done
    wait "$pid"
    local rc=$?
    [ "$rc" -eq 130 ] || { echo "exit $rc after Ctrl-C, wanted 130"; return 1; }
    ls "$tmp/sig$1"/neat/run-*/checkpoint >/dev/null 2>&1 || { echo "no checkpoint"; return 1; }
    # A graceful stop leaves no temporary file; an immediate exit may (the real files are
    # whole), and the resume clears it.
    if [ "$1" -eq 1 ] && find "$tmp/sig$1" -name '*.tmp.*' | grep -q .; then
        echo "temporary files left by a graceful stop"
        return 1
    fi
    "$neatm" "${long[@]}" --out "$tmp/sig$1" --resume || return 1
    ! find "$tmp/sig$1" -name '*.tmp.*' | grep -q . || { echo "temporary files left"; return 1; }
}
# kill -9 at some moment: every file is whole (old or new), and --resume still ends the same.
killed_then_resume() {
    "$neatm" "${long[@]}" --out "$tmp/kill" &
    local pid=$!
    for _ in $(seq 400); do
        ls "$tmp/kill"/neat/run-0[1-9]/checkpoint >/dev/null 2>&1 && break
        sleep 0.05
    done
    kill -9 "$pid"
    wait "$pid" 2>/dev/null
    for g in "$tmp"/kill/neat/run-*/champion.genome; do
        [ -e "$g" ] && { "$neatm" inspect "$g" >/dev/null || { echo "broken $g"; return 1; }; }
    done
    "$neatm" "${long[@]}" --out "$tmp/kill" --resume || return 1
    ! find "$tmp/kill" -name '*.tmp.*' | grep -q . || { echo "temporary files left"; return 1; }
}
check "uninterrupted long run" "$neatm" "${long[@]}" --out "$tmp/nosig"
check "kill -9, then --resume" killed_then_resume
check "Ctrl-C, then --resume" interrupt_then_resume 1
check "Ctrl-C twice (immediate exit), then --resume" interrupt_then_resume 2
check "resumed runs equal the uninterrupted one" python3 -c "
import json
def records(d):
    s = json.load(open(d + '/summary.json'))
    for r in s['records']:
        r.pop('ms_per_generation')
    return s['records']
whole = records('$tmp/nosig')
assert len(whole) == 8
assert records('$tmp/sig1') == whole
assert records('$tmp/sig2') == whole
assert records('$tmp/kill') == whole
"
check "a resume refuses a changed spec and says what changed" exits_saying 2 'neat.c1: 1 -> 2' \
    "$neatm" "${long[@]}" --out "$tmp/sig1" --resume --set neat.c1=2

finish
