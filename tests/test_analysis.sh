#!/usr/bin/env bash
# The analysis scripts on a small results folder made by a real `neatm run`: what they print
# and the files they write must agree with the run's summary.
set -u
neatm=$1
src=$2
if ! python3 -c "import numpy, scipy, matplotlib" 2>/dev/null; then
    echo "numpy, scipy or matplotlib missing: pip install -r analysis/requirements.txt"
    exit 77 # meson: skipped (test.sh installs them)
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"

for env in 1 3; do
    cat >"$tmp/env$env.spec" <<EOF2
include: $src/specs/table2_env$env.spec
runs: 3
generations: 3
epochs: 2
sim:
  steps: 150
  max_step: 0.013   # Table I's: teams gather something in 150 steps, so runs differ
neat:
  population: 8
EOF2
    check "a real run for environment $env" "$neatm" run "$tmp/env$env.spec" --out "$tmp/env$env" --quiet
done

check "figure2.py runs" python3 "$src/analysis/figure2.py" "$tmp/env3" "$tmp/env1" --out "$tmp/fig"
cp "$tmp/out" "$tmp/figure2.out"
for f in figure2.png figure2.svg table.md; do
    check "figure2.py wrote $f" test -s "$tmp/fig/$f"
done
check "the table lists both environments in order, both methods, beside the paper" python3 -c "
lines = open('$tmp/fig/table.md').read().splitlines()
rows = [l for l in lines if l.startswith('| env ')]
assert [r.split('|')[1].strip() for r in rows[:4]] == ['env 1'] * 2 + ['env 3'] * 2, rows
assert '| 65% |' in rows[0] and '| 45% |' in rows[1], rows[:2]   # the paper's env 1 maxima
assert '| 93% |' in rows[2] and '| 88% |' in rows[3], rows[2:4]
"
check "the table's numbers are the run's" python3 -c "
import json
s = json.load(open('$tmp/env1/summary.json'))
perf = [r['best_task_performance'] for r in s['records'] if r['method'] == 'neatm']
row = [l for l in open('$tmp/fig/table.md') if l.startswith('| env 1 | NEAT-M')][0]
cells = [c.strip() for c in row.split('|')]
assert cells[4] == '%.1f%%' % (sum(perf) / len(perf)), (cells, perf)
assert cells[5] == '%.1f%%' % max(perf), (cells, perf)
"
check "t-tests printed for both fitness measures" bash -c \
    "grep -c '^| env [13] | \(average\|maximum\) |' '$tmp/figure2.out' | grep -qx 4"
check "the t-test is scipy's on the runs' values" python3 -c "
import json
import numpy as np
from scipy import stats
s = json.load(open('$tmp/env3/summary.json'))
a = [r['best_fitness'] for r in s['records'] if r['method'] == 'neatm']
b = [r['best_fitness'] for r in s['records'] if r['method'] == 'neat']
t, p = stats.ttest_ind(a, b)
assert p == p, ('the runs do not differ: nothing is tested', a, b)
row = [l for l in open('$tmp/fig/table.md') if l.startswith('| env 3 | maximum')][0]
assert ('| %.2f | %.3g |' % (t, p)) in row, (row, t, p)
# Which is better, said both ways: a significant NEAT win is not hidden behind a 'no'.
want = ('neither (not significant)' if p >= 0.05 else
        'NEAT-M' if np.mean(a) > np.mean(b) else 'NEAT')
assert row.rstrip().endswith('| %s |' % want), (row, want)
"
check "curves.py runs" python3 "$src/analysis/curves.py" "$tmp/env1" "$tmp/env3" --out "$tmp/fig"
check "curves.py wrote the figure" test -s "$tmp/fig/curves.png"
check "a folder that is not a results folder is refused" bash -c \
    "! python3 '$src/analysis/figure2.py' '$tmp' --out '$tmp/x' 2>&1 | grep -q 'not a neatm results folder' && exit 1;
     ! python3 '$src/analysis/figure2.py' '$tmp' --out '$tmp/x' >/dev/null 2>&1"

finish
