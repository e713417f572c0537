#!/usr/bin/env bash
# The neatm command as a user meets it: help, bad input, a small run, show round trip.
set -u
neatm=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'umount "$tmp/full" 2>/dev/null; rm -rf "$tmp"' EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"
use_project_python "$src"

check "--help lists the commands" bash -c "'$neatm' --help | grep -q 'run SPEC'"
check "run --help names every option" bash -c \
    "'$neatm' run --help | grep -q -- '--generations' && '$neatm' run --help | grep -q -- '--set KEY=VALUE'"
check "unknown command exits 2" exits_with 2 "$neatm" frobnicate
check "unknown option exits 2 and names it" exits_saying 2 "'--frob'" \
    "$neatm" run "$src/specs/xor.spec" --frob
check "missing spec argument exits 2" exits_with 2 "$neatm" run
# One parser for every command: the same refusals in the same words.
for command in run validate show bench inspect replay summarize; do
    check "$command refuses an unknown option like the others" \
        exits_saying 2 "^neatm $command: unknown option '--frob' (see 'neatm $command --help')" \
        "$neatm" "$command" --frob
done
for line in "run x --out" "replay x --svg" "inspect x --svg" "bench --case" "show x --set"; do
    words=($line)
    check "'$line' (no value) says the option needs one" \
        exits_saying 2 "^neatm ${words[0]}: ${words[-1]} needs " "$neatm" "${words[@]}"
done
check "a count out of range says its range" exits_saying 2 "--generation expects an integer from 0 to" \
    "$neatm" replay x --generation -3
check "progress names runs as their folders do" bash -c \
    "'$neatm' run '$src/specs/xor.spec' --runs 1 --generations 2 --out '$tmp/named' 2>&1 >/dev/null |
     grep -q '^neat/run-00 (of 1): 2 generations'"
check "help for an unknown command exits 2 and names it" exits_saying 2 "no command 'bogus'" \
    "$neatm" help bogus
check "--key=value works as --key value" bash -c \
    "'$neatm' run '$src/specs/xor.spec' --runs=1 --generations=2 --set=neat.population=40 \
         --out='$tmp/eq' --quiet &&
     grep -qx 'runs: 1' '$tmp/eq/spec.resolved.yaml' &&
     grep -qx 'generations: 2' '$tmp/eq/spec.resolved.yaml' &&
     grep -qx '  population: 40' '$tmp/eq/spec.resolved.yaml'"
check "a key without its section suggests the section's key" exits_saying 2 \
    "unknown key 'population' (did you mean 'neat.population'?)" \
    "$neatm" validate "$src/specs/xor.spec" --set population=3

printf 'runs: 2\nneat:\n  popluation: 10\n  c1: x\n' >"$tmp/bad.spec"
check "bad spec exits 2" exits_with 2 "$neatm" run "$tmp/bad.spec" --out "$tmp/bad-out"
check "bad spec reports each error at its place" bash -c \
    "'$neatm' validate '$tmp/bad.spec' 2>&1 | grep -q 'bad.spec:3:3: unknown key' &&
     '$neatm' validate '$tmp/bad.spec' 2>&1 | grep -q 'bad.spec:4:7: neat.c1 expects a number'"
check "bad spec writes nothing" test ! -e "$tmp/bad-out"
check "bad --runs value exits 2" exits_with 2 "$neatm" run "$src/specs/xor.spec" --runs x --out "$tmp/x"
check "bad --runs writes nothing" test ! -e "$tmp/x"

# Hostile input: refused at its place with exit 2, quickly, and nothing written.
refused_at() { # WANT ARGS...: neatm ARGS exits 2 and its first message matches WANT
    local want=$1
    shift
    "$neatm" "$@" >"$tmp/refused.out" 2>"$tmp/refused.err"
    local rc=$?
    [ "$rc" -eq 2 ] || { echo "exit $rc, wanted 2"; head -c 300 "$tmp/refused.err"; return 1; }
    head -1 "$tmp/refused.err" | grep -q -- "$want" || { head -c 300 "$tmp/refused.err"; return 1; }
}
repeat() { printf "%${2}s" '' | tr ' ' "$1"; } # CHAR COUNT
check "130,000 signs in --set are refused, not a crash" refused_at \
    '^--set:1:6: runs expects an integer, got .* (expression nested deeper than 64 levels' \
    validate "$src/specs/xor.spec" --set "runs=$(repeat - 130000)1"
check "130,000 parentheses in --set are refused" refused_at \
    '^--set:1:9: neat.c1 expects a number, got .* (expression nested deeper than 64 levels' \
    run "$src/specs/xor.spec" --out "$tmp/deep-out" --set "neat.c1=$(repeat '(' 130000)1"
{ printf 'runs: '; repeat '[' 100000; echo; } >"$tmp/deep.spec"
check "YAML nested 100,000 deep is refused at the 65th level" refused_at \
    "deep.spec:1:70: YAML nested deeper than 64 levels" run "$tmp/deep.spec" --out "$tmp/deep-out"
seq 200000 | sed 's/^/k/; s/$/: 1/' >"$tmp/keys.spec"
check "200,000 unknown keys: 50 messages and the count" bash -c \
    "'$neatm' validate '$tmp/keys.spec' 2>'$tmp/keys.err'; [ \$? -eq 2 ] &&
     [ \$(wc -l <'$tmp/keys.err') -eq 52 ] && tail -1 '$tmp/keys.err' | grep -qx '200000 errors in .*keys.spec' &&
     grep -q '^... and 199950 more errors' '$tmp/keys.err'"
check "generations: 1e9 is refused (it once asked for 152 GB)" refused_at \
    '^--set:1:13: generations = 1e9 is out of range: must be in \[1, 100000\]' \
    run "$src/specs/xor.spec" --out "$tmp/deep-out" --set generations=1e9
check "refused specs write nothing" test ! -e "$tmp/deep-out"
mkdir "$tmp/cwd"
check "--out '' is refused (it once overflowed the heap)" exits_saying 2 '--out needs a folder' \
    bash -c "cd '$tmp/cwd' && exec '$neatm' run '$src/specs/xor.spec' --out '' --quiet"
check "--out '' writes nothing" bash -c "[ -z \"\$(ls -A '$tmp/cwd')\" ]"

check "validate accepts the shipped xor spec" "$neatm" validate "$src/specs/xor.spec"
check "validate accepts the shipped pole specs" bash -c \
    "'$neatm' validate '$src/specs/pole_markov.spec' && '$neatm' validate '$src/specs/pole_nonmarkov.spec'"
check "the pole specs' recurrent settings survive show" bash -c \
    "'$neatm' show '$src/specs/pole_nonmarkov.spec' | grep -q '^  recurrent: true' &&
     '$neatm' show '$src/specs/pole_markov.spec' | grep -q '^  recurrent: false'"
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
check "no temporary files left" bash -c "! find '$tmp/run' -name '*neatm-tmp*' | grep -q ."
check "non-tty progress is a line per run" bash -c "[ \$(grep -c '^neat/run-0[0-2] (of 3)' '$tmp/run.err') -eq 3 ]"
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
    # one thread spends at most the wall time on the CPU (5% for the clocks' rounding)
    assert c['robot_steps_per_cpu_second'] >= 0.95 * c['robot_steps_per_second'], case
    # the robot-steps simulated are some of all robot-steps, the same share per wall and CPU
    s, a = c['simulated_robot_steps_per_second'], c['robot_steps_per_second']
    assert 0 < s <= a, case
    assert abs(c['simulated_robot_steps_per_cpu_second'] / c['robot_steps_per_cpu_second'] - s / a) < 1e-3, case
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
  max_step: 0.013   # Table I's: teams gather something in 150 steps, so replays compare non-zero fitness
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
assert len(r['champion']['sensors']) == 5, r
assert all(k in r for k in ['best_fitness', 'best_generation', 'final_mean_fitness'])
"
check "seeds are in the summary as strings too (64 bits survive jq and JavaScript)" python3 -c "
import json
d = json.load(open('$tmp/g/summary.json'))
assert d['seed_string'] == str(d['seed']), d
assert all(r['seed_string'] == str(r['seed']) and r['seed'] > 2**53 for r in d['records']), d
"
# replays_recorded GENOME: replay matches a recorded fitness that is not 0 (0 = 0 proves nothing).
replays_recorded() {
    local out
    out=$("$neatm" replay "$1" --spec "$tmp/tiny.spec") || return 1
    echo "$out" | grep -q '^recorded fitness .*: the same$' || { echo "$out"; return 1; }
    ! echo "$out" | grep -q '^recorded fitness 0:' || { echo "recorded fitness 0: $1"; return 1; }
}
check "replay gives the recorded fitness (NEAT-M)" replays_recorded "$tmp/g/neatm/run-00/champion.genome"
check "replay gives the recorded fitness (NEAT)" replays_recorded "$tmp/g/neat/run-00/champion.genome"
check "replay without --spec reads the results folder's own spec" bash -c \
    "'$neatm' replay '$tmp/g/neat/run-00/champion.genome' | grep -q '^recorded fitness .*: the same$'"
# Under neat.recurrent (cycles, links out of outputs) and another bias value, replay drives a
# genome, or a team, with the networks its run evaluated it with, each lifetime from a fresh
# state (before: refused for a link out of an output, or a lone genome compiled feed-forward,
# the bias 1, the state carried from one lifetime to the next).
replays_its_folder() { # GENOME: the replay of its folder's spec gives the recorded fitness
    "$neatm" replay "$1" | grep -q '^recorded fitness .*: the same$'
}
recurrent=(--set neat.recurrent=true --set neat.add_link=0.5 --quiet --threads 2)
check "a recurrent gathering run, bias 0.5" "$neatm" run "$tmp/tiny.spec" --out "$tmp/rec" \
    --runs 1 --seed 3 --set neat.bias_value=0.5 "${recurrent[@]}"
check "a recurrent team's run" "$neatm" run "$tmp/tiny.spec" --out "$tmp/rec3" --set team.roles=3 \
    "${recurrent[@]}"
for g in rec/neat/run-00 rec/neatm/run-00 rec3/neat/run-00 rec3/neatm/run-01; do
    check "replay of a recurrent champion ($g)" replays_its_folder "$tmp/$g/champion.genome"
done
check "replay with another run's seed says different and exits 4" exits_saying 4 \
    'does not give the recorded fitness' "$neatm" replay "$tmp/g/neat/run-00/champion.genome" \
    --spec "$tmp/tiny.spec" --seed 12345 --generation 0
# neat run-00's seed, 9891046008684798548, is above 2^63: it must not be clamped to 2^63 - 1.
cp "$tmp/g/neat/run-00/champion.genome" "$tmp/loose.genome"
check "replay --seed takes every 64-bit seed" bash -c \
    "'$neatm' replay '$tmp/loose.genome' --spec '$tmp/tiny.spec' \
         --seed \$(sed -n 's/^seed //p' '$tmp/g/neat/run-00/run.txt') \
         --generation \$(sed -n 's/^best_generation //p' '$tmp/g/neat/run-00/run.txt') |
     grep -q '^recorded fitness .*: the same$'"
check "replay --seed above 2^64 - 1 is refused" exits_saying 2 "--seed expects" \
    "$neatm" replay "$tmp/loose.genome" --spec "$tmp/tiny.spec" --seed 18446744073709551616 \
    --generation 0
check "replay --generation beyond an int is refused" exits_saying 2 "--generation expects" \
    "$neatm" replay "$tmp/loose.genome" --spec "$tmp/tiny.spec" --seed 1 --generation 4294967296
# More epochs than a replay lists (64): every one still counts, as in the run.
printf 'include: tiny.spec\nepochs: 70\ngenerations: 1\n' >"$tmp/many.spec"
check "run with 70 epochs" "$neatm" run "$tmp/many.spec" --only neat:0 --threads 2 --out "$tmp/many" --quiet
check "replay over 70 epochs gives the recorded fitness" bash -c \
    "'$neatm' replay '$tmp/many/neat/run-00/champion.genome' --spec '$tmp/many.spec' >'$tmp/many.txt' &&
     grep -q ': the same$' '$tmp/many.txt' && grep -q 'over 70 lifetimes' '$tmp/many.txt' &&
     grep -q 'lifetimes 65 to 70 counted above, not listed' '$tmp/many.txt'"
check "replay --html over 70 epochs keeps the first 64 lifetimes" bash -c \
    "'$neatm' replay '$tmp/many/neat/run-00/champion.genome' --spec '$tmp/many.spec' \
         --html '$tmp/many.html' >/dev/null &&
     [ \$(grep -o '{\"stride\":' '$tmp/many.html' | wc -l) -eq 64 ] &&
     grep -q '\"epochs\":70,' '$tmp/many.html'"
check "replay draws the end of a lifetime" bash -c \
    "'$neatm' replay '$tmp/g/neat/run-00/champion.genome' --spec '$tmp/tiny.spec' --svg '$tmp/end.svg' >/dev/null &&
     grep -q 'class=\"robot\"' '$tmp/end.svg'"
g_seed=$(sed -n 's/^seed //p' "$tmp/g/neat/run-00/run.txt")
g_gen=$(sed -n 's/^best_generation //p' "$tmp/g/neat/run-00/run.txt")
g_steps=$(sed -n 's/^  steps: //p' "$tmp/g/spec.resolved.yaml")
check "replay --svg has a title naming genome, generation, lifetime and seed, and the state" \
    bash -c "grep -q '>NEAT, run 0, generation $g_gen, lifetime 1 of [0-9]*, seed $g_seed</text>' '$tmp/end.svg' &&
             grep -q '>step $g_steps of $g_steps, [0-9]* of [0-9]* blocks gathered<' '$tmp/end.svg' &&
             grep -q 'class=\"swatch\"' '$tmp/end.svg' && grep -q '>gathering zone<' '$tmp/end.svg'"
check "inspect describes the body" bash -c "'$neatm' inspect '$tmp/g/neat/run-00/champion.genome' | grep -q 'body: 2 IR and 3 ultrasonic'"
check "inspect --dot is Graphviz" bash -c "'$neatm' inspect '$tmp/g/neatm/run-00/champion.genome' --dot | head -1 | grep -q '^digraph'"
check "inspect --svg draws every sensor" bash -c \
    "'$neatm' inspect '$tmp/g/neat/run-00/champion.genome' --svg '$tmp/body.svg' && [ \$(grep -c 'class=\"cone\"' '$tmp/body.svg') -eq 5 ]"
check "inspect --svg writes FOV and range per sensor type" bash -c \
    "grep -q '>IR: FOV 11.5° (0.2 rad), range 0.005<' '$tmp/body.svg' &&
     grep -q '>ultrasonic: FOV 69.9° (1.22 rad), range 0.1<' '$tmp/body.svg'"
# The body's picture: cones to the scale its bar states (NEAT's fixed body: IR range 0.005,
# ultrasonic 0.1), on a canvas cropped to what is drawn.
cat >"$tmp/body_svg.py" <<'EOF2'
import math, re, sys
svg = open(sys.argv[1]).read()
W, H = (float(v) for v in re.search(r'<svg [^>]*width="([\d.]+)" height="([\d.]+)"', svg).groups())
assert re.search(r'viewBox="0 0 %g %g"' % (W, H), svg), 'viewBox is not the canvas'
bar = re.search(r'<line class="scale-bar" x1="([\d.]+)" y1="[\d.]+" x2="([\d.]+)"', svg)
value = float(re.search(r'>scale: the bar is ([\d.]+) of the arena\'s side', svg).group(1))
px_per_unit = (float(bar.group(2)) - float(bar.group(1))) / value
cones = re.findall(r'<path class="cone" d="([^"]*)" fill="(#\w+)"', svg)
assert len(cones) == 5, cones
xs, ys = [], []
for d, fill in cones:
    numbers = [float(v) for v in re.findall(r'-?[\d.]+', d)]
    radius = numbers[4]
    true_range = {'#d62728': 0.005, '#1f77b4': 0.1}[fill]
    assert abs(radius / true_range / px_per_unit - 1) < 0.01, (radius, true_range, px_per_unit)
    (ax, ay, x1, y1), (x2, y2) = numbers[:4], numbers[9:11]
    a1 = math.atan2(y1 - ay, x1 - ax)
    sweep = (math.atan2(y2 - ay, x2 - ax) - a1 + math.pi) % (2 * math.pi) - math.pi
    arc = [a1 + sweep * k / 50 for k in range(51)]  # the arc's bulge counts too
    xs += [ax] + [ax + radius * math.cos(a) for a in arc]
    ys += [ay] + [ay + radius * math.sin(a) for a in arc]
for cx, cy, r in re.findall(r'<circle [^>]*cx="([\d.]+)" cy="([\d.]+)" r="([\d.]+)"', svg):
    xs += [float(cx) - float(r), float(cx) + float(r)]
    ys += [float(cy) - float(r), float(cy) + float(r)]
assert min(xs) >= 0 and max(xs) <= W and min(ys) >= 0 and max(ys) <= H, 'drawn off the canvas'
texts = [(float(x), float(y), len(t)) for x, y, t in re.findall(r'<text x="([\d.]+)" y="([\d.]+)"[^>]*>([^<]*)<', svg)]
left = min(xs + [x for x, _, _ in texts])
top = min(ys + [y - 12 for _, y, _ in texts])
right = max(xs + [x + 0.6 * 12 * n for x, _, n in texts])
assert left < 16 and top < 16 and H - max(ys) < 16 and abs(W - right) < 40, \
    'not cropped: %g %g %g %g of %g x %g' % (left, top, W - right, H - max(ys), W, H)
EOF2
check "inspect --svg draws cones to its stated scale on a cropped canvas" python3 "$tmp/body_svg.py" "$tmp/body.svg"
# --dot: bias and inputs on one rank, the outputs named as the wheels they drive (the first
# output node the left), disabled links grey, width by |weight|. A copy of the NEAT-M
# champion with its last link disabled has one of each (the checksum recomputed as the writer
# does, FNV-1a of everything before it).
python3 - "$tmp/g/neatm/run-00/champion.genome" "$tmp/disabled.genome" <<'EOF2'
import sys
lines = open(sys.argv[1]).read().split('\n')
lines = lines[:lines.index('end') + 1]
at = next(i for i, line in enumerate(lines) if line.startswith('conns '))
last = at + int(lines[at].split()[1])
fields = lines[last].split()
fields[4] = '0'
lines[last] = ' '.join(fields)
text = '\n'.join(lines) + '\n'
h = 0xcbf29ce484222325
for b in text.encode():
    h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
open(sys.argv[2], 'w').write(text + 'checksum %016x\n' % h)
EOF2
cat >"$tmp/dot.py" <<'EOF2'
import re, sys
genome, dot = open(sys.argv[1]).read(), open(sys.argv[2]).read()
nodes = re.search(r'^nodes (\d+)\n((?:.*\n)*?)conns', genome, re.M).group(2).split('\n')
kinds = dict(line.split() for line in nodes if line)
inputs = {i for i, k in kinds.items() if k in ('bias', 'input')}
outputs = [i for i, k in kinds.items() if k == 'output']
rank = lambda which: set(re.search(r'\{ *rank=%s;([^}]*)\}' % which, dot).group(1).split(';')) - {'', ' '}
assert {n.strip() for n in rank('source')} == {'n' + i for i in inputs}, (rank('source'), inputs)
assert {n.strip() for n in rank('sink')} == {'n' + i for i in outputs}, (rank('sink'), outputs)
assert not re.search(r'\]; *\n? *n\d+ \[[^]]*rank=', dot), 'rank is not a node attribute'
for node, name in zip(outputs, ('left wheel', 'right wheel')):
    assert re.search(r'n%s \[label="%s' % (node, name), dot), (node, name)
edges = re.findall(r'n\d+ -> n\d+ \[([^]]*)\]', dot)
disabled = [e for e in edges if 'dashed' in e]
conns = re.search(r'^conns (\d+)\n((?:.*\n)*?)(?:sensors|end)', genome, re.M).group(2).split('\n')
off = sum(1 for line in conns if line and line.split()[4] == '0')  # the one we disabled, and any before
assert off >= 1 and len(disabled) == off, (disabled, off)
assert all('color="#aaaaaa"' in e for e in disabled), disabled
assert all('color="#aaaaaa"' not in e for e in edges if 'dashed' not in e), edges
width = [(abs(float(re.search(r'label="([-\d.]+)"', e).group(1))),
          float(re.search(r'penwidth=([\d.]+)', e).group(1))) for e in edges]
assert len({w for w, _ in width}) > 1, width
for w1, p1 in width:
    for w2, p2 in width:
        assert w1 <= w2 or p1 > p2, ('not wider by weight', width)
EOF2
check "inspect --dot: bias on the input rank, wheels named, disabled grey, width by weight" \
    bash -c "'$neatm' inspect '$tmp/disabled.genome' --dot >'$tmp/disabled.dot' &&
             python3 '$tmp/dot.py' '$tmp/disabled.genome' '$tmp/disabled.dot'"
# Graphviz itself, where it is installed: no warnings, and the ranks hold in its layout.
if command -v dot >/dev/null; then
    check "Graphviz lays the inputs out in one column, the wheels in another" bash -c \
        "dot -Tplain '$tmp/disabled.dot' 2>'$tmp/dot.err' >'$tmp/disabled.plain' && [ ! -s '$tmp/dot.err' ] &&
         python3 -c \"
import re
plain = open('$tmp/disabled.plain').read()
x = dict(re.findall(r'^node (n\\d+) ([\\d.]+)', plain, re.M))
dot = open('$tmp/disabled.dot').read()
for which in ('source', 'sink'):
    members = re.findall(r'n\\d+', re.search(r'rank=%s;([^}]*)' % which, dot).group(1))
    assert len({x[n] for n in members}) == 1, (which, members, x)
\""
fi
check "inspect --dot of an XOR genome names no wheels" bash -c \
    "'$neatm' run '$src/specs/xor.spec' --runs 1 --generations 2 --out '$tmp/xor-dot' --quiet &&
     '$neatm' inspect '$tmp/xor-dot/neat/run-00/champion.genome' --dot >'$tmp/xor.dot' &&
     grep -q 'label=\"out ' '$tmp/xor.dot' && ! grep -q wheel '$tmp/xor.dot'"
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
check "replay refuses a genome with more inputs than its sensors + 1" exits_saying 2 'needs 6 inputs' \
    "$neatm" replay "$tmp/more_inputs.genome" --spec "$tmp/tiny.spec"
check "inspect refuses it too" exits_with 2 "$neatm" inspect "$tmp/more_inputs.genome"
check "replay refuses a genome with more outputs than the two motors" exits_saying 2 \
    '3 outputs where the task has 2' "$neatm" replay "$tmp/more_outputs.genome" --spec "$tmp/tiny.spec"
printf 'neatm-genome 1\nfitness 0x0p+0\n' >"$tmp/broken.genome"
check "a truncated genome is refused with its line" exits_saying 2 'broken.genome:3: ' \
    "$neatm" inspect "$tmp/broken.genome"

# The same runs one by one with --only into another folder, then summarize: the same results.
for job in neatm:0 neatm:1 neat:0 neat:1; do
    check "--only $job" "$neatm" run "$tmp/tiny.spec" --only "$job" --threads 1 --out "$tmp/split" --quiet
done
check "--only runs leave summary.json to summarize" test ! -e "$tmp/split/summary.json"
check "summarize rebuilds the summary" "$neatm" summarize "$tmp/split"
check "summarize names the spec the folder was made with" python3 -c "
import json
assert json.load(open('$tmp/split/summary.json'))['spec'] == 'tiny'
"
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

# Finished runs are checked: run.txt carries its own checksum and those of its files.
cp -r "$tmp/split" "$tmp/damaged"
sed -i 's/^best_fitness 0x1\.\(.\)/best_fitness 0x1.f\1/' "$tmp/damaged/neat/run-01/run.txt"
check "summarize leaves out a corrupted run, saying so" exits_saying 0 \
    "damaged/neat/run-01/run.txt: corrupted (checksum mismatch)" "$neatm" summarize "$tmp/damaged"
check "a resume refuses a corrupted run" exits_saying 2 "run-01/run.txt: corrupted" \
    "$neatm" run "$tmp/tiny.spec" --out "$tmp/damaged" --resume --quiet

# FIFOs where neatm reads a file: refused at once, never waited on (timeout: a watchdog).
mkfifo "$tmp/fifo.genome"
check "inspect refuses a FIFO" exits_saying 2 "fifo.genome: not a regular file" \
    timeout -k 5 60 "$neatm" inspect "$tmp/fifo.genome"
check "replay refuses a FIFO" exits_saying 2 "fifo.genome: not a regular file" \
    timeout -k 5 60 "$neatm" replay "$tmp/fifo.genome" --spec "$tmp/tiny.spec"
cp -r "$tmp/split" "$tmp/fifo"
rm "$tmp/fifo/neat/run-00/run.txt"
mkfifo "$tmp/fifo/neat/run-00/run.txt"
check "a resume refuses a FIFO run.txt" exits_saying 2 "run-00/run.txt: not a regular file" \
    timeout -k 5 60 "$neatm" run "$tmp/tiny.spec" --out "$tmp/fifo" --resume --quiet

# An array of --only jobs at once into one folder, each with --resume: they all succeed, and
# only their own temporaries are theirs to remove (a user's notes.tmp.txt stays).
par=(run "$src/specs/xor.spec" --runs 6 --generations 30 --set stop_when_solved=false --quiet
     --threads 1)
parallel_only_jobs() {
    local out=$tmp/par pids=() failed=0
    mkdir -p "$out/neat/run-02"
    echo mine >"$out/notes.tmp.txt"
    echo mine >"$out/neat/run-02/notes.tmp.txt"
    for r in 0 1 2 3 4 5; do
        "$neatm" "${par[@]}" --only "neat:$r" --resume --out "$out" 2>"$tmp/par.$r.err" &
        pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p" || failed=$((failed + 1)); done
    [ "$failed" -eq 0 ] || { echo "$failed of 6 jobs failed"; cat "$tmp"/par.*.err; return 1; }
    [ ! -e "$out/summary.json" ] || { echo "an --only job wrote summary.json"; return 1; }
    [ -e "$out/notes.tmp.txt" ] && [ -e "$out/neat/run-02/notes.tmp.txt" ] ||
        { echo "a user's notes.tmp.txt was removed"; return 1; }
    "$neatm" summarize "$out" >/dev/null
}
check "parallel --only --resume jobs into one folder" parallel_only_jobs
check "a whole run for them" "$neatm" "${par[@]}" --out "$tmp/par-whole"
check "their summary equals the whole run's (timing aside)" python3 -c "
import json
def records(d):
    s = json.load(open(d + '/summary.json'))
    for r in s['records']:
        r.pop('ms_per_generation')
    return s['records']
assert len(records('$tmp/par-whole')) == 6
assert records('$tmp/par') == records('$tmp/par-whole')
"

# A write that fails ends the run at once, naming the file and the reason.
write_fails_at_once() { # DIR REASON
    "$neatm" run "$src/specs/xor.spec" --runs 2 --generations 30 --set stop_when_solved=false \
        --threads 1 --out "$1" 2>"$tmp/full.err"
    local rc=$?
    [ "$rc" -eq 1 ] || { echo "exit $rc, wanted 1"; cat "$tmp/full.err"; return 1; }
    grep -q "cannot write $1/.*: $2" "$tmp/full.err" ||
        { echo "does not say 'cannot write FILE: $2'"; cat "$tmp/full.err"; return 1; }
    ! grep -q '^neat/run-.* (of ' "$tmp/full.err" || # no run finished
        { echo "went on after the failed write"; cat "$tmp/full.err"; return 1; }
}
beyond_ulimit() { (ulimit -f 8 && write_fails_at_once "$tmp/big" 'File too large'); }
check "past ulimit -f: EFBIG, not a silent SIGXFSZ" beyond_ulimit
mkdir "$tmp/full"
if mount -t tmpfs -o size=200k neatm-test "$tmp/full" 2>/dev/null; then
    check "on a full file system: ENOSPC, at once" write_fails_at_once "$tmp/full/run" \
        'No space left on device'
    umount "$tmp/full"
else
    echo "skipped: the full file system check (cannot mount a small tmpfs here)"
fi

# The folder is synced after each rename, so that a crash cannot undo a committed file.
synced_after_rename() {
    # LeakSanitizer cannot run under ptrace.
    ASAN_OPTIONS=${ASAN_OPTIONS:-}:detect_leaks=0 strace -f -y -e trace=rename,renameat,renameat2,fsync -o "$tmp/strace.log" \
        "$neatm" run "$src/specs/xor.spec" --runs 1 --generations 3 --quiet --out "$tmp/synced" ||
        return 1
    python3 - "$tmp/strace.log" <<'EOF2'
import re, sys, os
renames = synced = 0
expect = {}  # pid -> the folder whose fsync must come next
for line in open(sys.argv[1]):
    pid = line.split()[0]
    m = re.search(r'rename(?:at2?)?\(.*"([^"]*)"(?:, \w+)?\) = 0', line)
    if m:
        renames += 1
        expect[pid] = os.path.dirname(m.group(1))
        continue
    m = re.search(r'fsync\(\d+<([^>]*)>\)', line)
    if m and pid in expect:
        assert m.group(1) == expect.pop(pid), line
        synced += 1
assert renames > 3 and synced == renames, (renames, synced)
EOF2
}
if strace -o /dev/null true 2>/dev/null; then
    check "every rename is followed by an fsync of its folder" synced_after_rename
else
    echo "skipped: the folder sync check (no strace here)"
fi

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
    if [ "$1" -eq 1 ] && find "$tmp/sig$1" -name '*neatm-tmp*' | grep -q .; then
        echo "temporary files left by a graceful stop"
        return 1
    fi
    "$neatm" "${long[@]}" --out "$tmp/sig$1" --resume || return 1
    ! find "$tmp/sig$1" -name '*neatm-tmp*' | grep -q . || { echo "temporary files left"; return 1; }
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
    ! find "$tmp/kill" -name '*neatm-tmp*' | grep -q . || { echo "temporary files left"; return 1; }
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

# Two runs into one folder: the second is refused, naming the folder and the holder, and
# writes nothing.
two_runs_into_one_folder() {
    "$neatm" "${long[@]}" --out "$tmp/busy" &
    local pid=$! rc=0
    for _ in $(seq 400); do # wait for the first checkpoint, at most 20 s
        ls "$tmp/busy"/neat/run-*/checkpoint >/dev/null 2>&1 && break
        sleep 0.05
    done
    exits_saying 3 "$tmp/busy is in use by another neatm (pid $pid on " \
        "$neatm" "${long[@]}" --seed 9 --out "$tmp/busy" || rc=1
    exits_saying 3 "$tmp/busy is in use" "$neatm" "${long[@]}" --only neat:7 --out "$tmp/busy" ||
        rc=1
    grep -q '^seed: 1$' "$tmp/busy/spec.resolved.yaml" ||
        { echo "the refused run rewrote spec.resolved.yaml"; rc=1; }
    [ ! -e "$tmp/busy/neat/run-07" ] || { echo "the refused --only run wrote its folder"; rc=1; }
    kill -INT "$pid"
    wait "$pid"
    return $rc
}
check "a second run into a folder in use is refused" two_runs_into_one_folder

# Heterogeneous teams (team.roles): the champion is a team that replays to its recorded
# fitness and inspects role by role; kill -9 and --resume end with a never-killed run's files.
cat >"$tmp/roles.spec" <<EOF2
include: $tmp/tiny.spec
methods: [neatm]
runs: 1
generations: 60
team:
  roles: 2
EOF2
check "team run" "$neatm" run "$tmp/roles.spec" --threads 2 --out "$tmp/roles" --quiet
check "a team's champion replays to its fitness" "$neatm" replay "$tmp/roles/neatm/run-00/champion.genome"
check "inspect describes each role of a team" bash -c "'$neatm' inspect '$tmp/roles/neatm/run-00/champion.genome' | grep -q '^role 1 of 2:'"
check "inspect --role K draws one role's body" "$neatm" inspect "$tmp/roles/neatm/run-00/champion.genome" --role 1 --svg "$tmp/role1.svg"
check "inspect --svg of a team needs --role" exits_saying 2 "a team of 2 roles: --dot and --svg need --role" \
    "$neatm" inspect "$tmp/roles/neatm/run-00/champion.genome" --svg "$tmp/team.svg"
check "a team replay under a one-role spec is refused" exits_saying 2 "a team of 2 genomes, but the spec's team.roles is 3" \
    "$neatm" replay "$tmp/roles/neatm/run-00/champion.genome" --set team.roles=3
check "a team's HTML replay lists each role's body" bash -c "'$neatm' replay '$tmp/roles/neatm/run-00/champion.genome' --html '$tmp/roles.html' >/dev/null &&
    grep -q '\"roles\":\[{\"fov\":' '$tmp/roles.html' && [ \$(grep -o '\"sensors\":\[' '$tmp/roles.html' | wc -l) -eq 3 ]"
team_killed_then_resume() {
    "$neatm" run "$tmp/roles.spec" --threads 2 --out "$tmp/roles-kill" --quiet &
    local pid=$!
    for _ in $(seq 400); do
        [ -e "$tmp/roles-kill/neatm/run-00/checkpoint" ] && break
        sleep 0.05
    done
    sleep 0.3
    kill -9 "$pid"
    wait "$pid" 2>/dev/null
    [ ! -e "$tmp/roles-kill/neatm/run-00/run.txt" ] || { echo "the run ended before the kill"; return 1; }
    "$neatm" run "$tmp/roles.spec" --threads 2 --out "$tmp/roles-kill" --quiet --resume || return 1
    cmp "$tmp/roles/neatm/run-00/champion.genome" "$tmp/roles-kill/neatm/run-00/champion.genome" || return 1
    diff <(cut -d, -f1-$(( $(head -1 "$tmp/roles/neatm/run-00/generations.csv" | tr , '\n' | wc -l) - 2 )) "$tmp/roles/neatm/run-00/generations.csv") \
         <(cut -d, -f1-$(( $(head -1 "$tmp/roles/neatm/run-00/generations.csv" | tr , '\n' | wc -l) - 2 )) "$tmp/roles-kill/neatm/run-00/generations.csv")
}
check "a team run killed (kill -9) and resumed ends as one never killed" team_killed_then_resume

# A run whose folder cannot be made (a file named like the method's folder) fails before its
# first generation: a clear message, exit 1, and no undefined behaviour on the way out (the
# sanitized build's UBSan once caught a memcpy from the empty list of generation times).
mkdir -p "$tmp/blocked"
: >"$tmp/blocked/neat"
check "a run folder that cannot be made fails cleanly" bash -c \
    "'$neatm' run '$src/specs/xor.spec' --runs 1 --generations 2 --out '$tmp/blocked' --quiet \
         2>'$tmp/blocked.err'; [ \$? -eq 1 ] && grep -q 'blocked/neat' '$tmp/blocked.err' &&
     ! grep -q 'runtime error' '$tmp/blocked.err'"
# The moment between a whole-spec run's taking the folder's lock and its writing its pid there
# (flock(1) holds the lock with nothing written): a second run waits for the holder's words,
# and never mistakes it for --only runs; a shared holder is --only runs.
mkdir -p "$tmp/lockrace"
held_while() { # MODE COMMAND...: COMMAND while flock(1) holds the folder's lock in MODE
    local mode=$1
    shift
    flock "$mode" "$tmp/lockrace/.neatm-lock" sleep 2.5 &
    local holder=$!
    sleep 0.5
    "$@"
    local rc=$?
    wait "$holder" # its sleep holds the lock too: let it end rather than orphan it
    return $rc
}
check "an exclusive holder that has not written its pid is a whole-spec run, not --only runs" \
    held_while -x exits_saying 3 "in use by another neatm (a run of the whole spec" \
        "$neatm" run "$src/specs/xor.spec" --runs 1 --generations 1 --out "$tmp/lockrace" --quiet
check "a shared holder is --only runs" \
    held_while -s exits_saying 3 "in use by neatm --only runs" \
        "$neatm" run "$src/specs/xor.spec" --runs 1 --generations 1 --out "$tmp/lockrace" --quiet
# Small words that point at the problem: an option's "did you mean", a tab in YAML, an angle's
# limit written as pi.
check "an unknown option gets the closest of the command's own" exits_saying 2 \
    "unknown option '--generation' (did you mean '--generations'?)" \
    "$neatm" run "$src/specs/xor.spec" --generation 2 --out "$tmp/never"
check "an option far from all gets no guess" exits_saying 2 "unknown option '--bogus' (see" \
    "$neatm" validate "$src/specs/xor.spec" --bogus
printf 'include: %s/specs/xor.spec\nneat:\n\tpopulation: 10\n' "$src" >"$tmp/tab.spec"
check "a tab in YAML says so, where it is" exits_saying 2 \
    "tab.spec:3:1: a tab: tabs are not allowed in YAML indentation" \
    "$neatm" validate "$tmp/tab.spec"
check "an angle's limit reads pi, not pi plus the decimal slack" exits_saying 2 \
    "neatm.fov_max = 200deg is out of range: must be in (0, pi]" \
    "$neatm" validate "$src/specs/table2_env1.spec" --set neatm.fov_max=200deg
# 60,000 overrides: the last one wins. (They once cost a realloc each, quadratic: 40 s under
# AddressSanitizer; their time is measured by hand, not here.)
check "60,000 --set overrides load, the last one winning" bash -c "
    args=(); for i in \$(seq 60000); do args+=(--set neat.c1=\$((i % 7 + 1))); done
    '$neatm' show '$src/specs/xor.spec' \"\${args[@]}\" --set neat.c1=9.5 | grep -qx '  c1: 9.5'"
# A resume may lengthen runs still going, not finished ones (they keep no population): the
# folder would mix two lengths under one spec.resolved.yaml.
check "two finished runs of 3 generations" "$neatm" run "$src/specs/xor.spec" --runs 2 \
    --generations 3 --set stop_when_solved=false --out "$tmp/lengths" --quiet
check "a resume to 5 generations is refused, naming the finished run" exits_saying 2 \
    "cannot resume with generations 5: .*lengths/neat/run-00 finished at 3 generations" \
    "$neatm" run "$src/specs/xor.spec" --runs 2 --generations 5 --set stop_when_solved=false \
    --out "$tmp/lengths" --resume --quiet
check "and changes nothing: the spec still says 3" grep -qx 'generations: 3' "$tmp/lengths/spec.resolved.yaml"
check "more runs of the same length still resume" "$neatm" run "$src/specs/xor.spec" --runs 3 \
    --generations 3 --set stop_when_solved=false --out "$tmp/lengths" --resume --quiet
# A failed include stops there: one error, not the follow-on errors of the keys it would have
# brought (task gathering's sim.* read as unknown to xor).
printf 'include: nothere.spec\nruns: 2\nsim:\n  steps: 100\n' >"$tmp/badinclude.spec"
check "a failed include is the one error" bash -c \
    "! '$neatm' validate '$tmp/badinclude.spec' 2>'$tmp/badinclude.err' &&
     grep -q \"badinclude.spec:1:10: cannot include 'nothere.spec': No such file\" '$tmp/badinclude.err' &&
     grep -qx '1 error in .*badinclude.spec' '$tmp/badinclude.err'"
# neatm export: the champion's controller as one C99 file that compiles alone.
check "export writes a C file that compiles with -std=c99 -Wall -Werror" bash -c \
    "'$neatm' export '$tmp/g/neatm/run-00/champion.genome' --c '$tmp/ctrl.c' &&
     grep -q '^void neatm_controller(' '$tmp/ctrl.c' &&
     cc -std=c99 -Wall -Wextra -Werror -pedantic -c '$tmp/ctrl.c' -o '$tmp/ctrl.o'"
check "export without --c says what it needs" exits_saying 2 "needs --c FILE" \
    "$neatm" export "$tmp/g/neatm/run-00/champion.genome"
check "export of an XOR genome is refused, writing nothing" bash -c \
    "! '$neatm' export '$tmp/xor-dot/neat/run-00/champion.genome' --c '$tmp/xor.c' 2>'$tmp/xor.err' &&
     grep -q 'no body' '$tmp/xor.err' && [ ! -e '$tmp/xor.c' ]"
# inspect names the sensors the network ignores: a NEAT-M champion with one sensor unlinked
# (its only link removed or never made), and a fully linked NEAT one.
check "inspect says which sensors have no enabled link" bash -c \
    "'$neatm' inspect '$src/docs/results/runs/env1/neatm/run-01/champion.genome' >'$tmp/unlinked.txt' &&
     grep -q '; 1 of them with no enabled link: the network ignores it\$' '$tmp/unlinked.txt' &&
     [ \$(grep -c '; unlinked\$' '$tmp/unlinked.txt') -eq 1 ] &&
     ! '$neatm' inspect '$src/docs/results/runs/env1/neat/run-00/champion.genome' | grep -q unlinked"

# Exit statuses come from one table (cli/exit_status.c): the man page lists each one a command
# returns, and the commands return them.
check "the man page lists every exit status" bash -c \
    "'$neatm' help --man | sed -n '/^.SH EXIT STATUS/,/^.fi/p' >'$tmp/statuses' &&
     for s in 0 1 2 3 4 5 6 130; do grep -q \"^\$s  *[a-z]\" '$tmp/statuses' || { echo missing \$s; exit 1; }; done"
check "bench of an unknown case is a usage error (2)" exits_saying 2 "no case named 'nope'" \
    "$neatm" bench --case nope --seconds 0
finish
