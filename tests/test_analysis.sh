#!/usr/bin/env bash
# The analysis scripts on a small results folder made by a real `neatm run`: what they print
# and the files they write must agree with the run's summary.
set -u
neatm=$1
src=$2
. "$(dirname "$0")/lib.sh"
use_project_python "$src" numpy scipy matplotlib
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM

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
for f in figure2.png figure2.svg figure2.pdf table.md; do
    check "figure2.py wrote $f" test -s "$tmp/fig/$f"
done
check "the table lists both environments in order, both methods, not beside the paper" python3 -c "
text = open('$tmp/fig/table.md').read()
rows = [l for l in text.splitlines() if l.startswith('| env ')]
assert [r.split('|')[1].strip() for r in rows[:4]] == ['env 1\'s blocks'] * 2 + ['env 3\'s blocks'] * 2, rows
assert all('%' not in r.split('|')[6] for r in rows[:4]), rows   # no paper maxima at this scale
assert '/env1\` (env 1\'s blocks) has the paper\'s block mix but not its scale (generations 3, not 250; ' \
       'neat.population 8, not 100; epochs 2, not 5; sim.steps 150, not 10000)' in text, text
"
# The same runs said to be at the paper's scale (their resolved spec rewritten): now the
# paper's maxima stand beside them.
cp -r "$tmp/env1" "$tmp/env1-scaled"
sed -i 's/^generations: .*/generations: 250/; s/^epochs: .*/epochs: 5/; s/^  steps: .*/  steps: 10000/;
        s/^  population: .*/  population: 100/' "$tmp/env1-scaled/spec.resolved.yaml"
check "at the paper's scale the paper's maxima are beside ours" bash -c "
    python3 '$src/analysis/figure2.py' '$tmp/env1-scaled' --out '$tmp/fig-scaled' >/dev/null &&
    grep -q '^| env 1 | NEAT-M | .* | 65% | ' '$tmp/fig-scaled/table.md' &&
    grep -q '^| env 1 | NEAT | .* | 45% | ' '$tmp/fig-scaled/table.md' &&
    ! grep -q 'not its scale' '$tmp/fig-scaled/table.md'"
check "a run of NEAT-M alone" "$neatm" run "$tmp/env1.spec" --set 'methods=[neatm]' --runs 2 \
    --out "$tmp/neatm-only" --quiet
check "a one-method report has no tests table and no NEAT in its legend" bash -c "
    python3 '$src/analysis/figure2.py' '$tmp/neatm-only' --out '$tmp/fig-one' >/dev/null &&
    grep -q 'One method only' '$tmp/fig-one/table.md' && ! grep -q 'Welch' '$tmp/fig-one/table.md' &&
    ! grep -q '>NEAT<' '$tmp/fig-one/figure2.svg' && grep -q 'One method: no tests' '$tmp/fig-one/figure2.svg'"
check "beside a two-method folder, a one-method folder is named as left out of the tests" bash -c "
    python3 '$src/analysis/figure2.py' '$tmp/env3' '$tmp/neatm-only' --out '$tmp/fig-mixed' >/dev/null &&
    grep -q 'neatm-only\` (env 1.s blocks) has one method only: it is left out of the tests' '$tmp/fig-mixed/table.md' &&
    [ \$(grep -c '^| env 3.s blocks | \(average\|maximum\) |' '$tmp/fig-mixed/table.md') -eq 2 ]"

check "the table's numbers are the run's" python3 -c "
import json
s = json.load(open('$tmp/env1/summary.json'))
perf = [r['best_task_performance'] for r in s['records'] if r['method'] == 'neatm']
row = [l for l in open('$tmp/fig/table.md') if l.startswith('| env 1\'s blocks | NEAT-M')][0]
cells = [c.strip() for c in row.split('|')]
assert cells[4] == '%.1f%%' % (sum(perf) / len(perf)), (cells, perf)
assert cells[5] == '%.1f%%' % max(perf), (cells, perf)
"
check "t-tests printed for both fitness measures" bash -c \
    "grep -c \"^| env [13]'s blocks | \\(average\\|maximum\\) |\" '$tmp/figure2.out' | grep -qx 4"
check "the tests are scipy's Welch and Mann-Whitney on the runs' values, Holm-corrected" python3 -c "
import json
import numpy as np
from scipy import stats
s = json.load(open('$tmp/env3/summary.json'))
a = [r['best_fitness'] for r in s['records'] if r['method'] == 'neatm']
b = [r['best_fitness'] for r in s['records'] if r['method'] == 'neat']
t, p = stats.ttest_ind(a, b, equal_var=False)
u, q = stats.mannwhitneyu(a, b, alternative='two-sided')
assert p == p, ('the runs do not differ: nothing is tested', a, b)
rows = [l for l in open('$tmp/fig/table.md') if l.startswith('| env ') and ('| average |' in l or '| maximum |' in l)]
assert len(rows) == 4, rows
row = [l for l in rows if l.startswith('| env 3\'s blocks | maximum')][0]
cells = [c.strip() for c in row.split('|')]
assert cells[6] == '%.2f' % t, (cells, t)
# Holm over the table's four Welch p values (and, apart, its four Mann-Whitney ones), each
# computed here from the runs: environments 1 and 3, average and maximum fitness.
family = []
for env in ('env1', 'env3'):
    runs = json.load(open('$tmp/%s/summary.json' % env))['records']
    for key in ('final_mean_fitness', 'best_fitness'):
        x = [r[key] for r in runs if r['method'] == 'neatm']
        y = [r[key] for r in runs if r['method'] == 'neat']
        family.append(stats.ttest_ind(x, y, equal_var=False).pvalue)
order = sorted(family)
k = order.index(p)
adjusted = max(min(1, (4 - j) * w) for j, w in enumerate(order[:k + 1]))
assert cells[7] == '%.3g (%.3g)' % (p, adjusted), (cells[7], p, adjusted)
assert cells[8] == '%.3g' % u and cells[9].startswith('%.3g (' % q), (cells, u, q)
# The difference of the means and Welch's 95% interval around it.
va, vb = np.var(a, ddof=1) / len(a), np.var(b, ddof=1) / len(b)
df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
half = stats.t.ppf(0.975, df) * np.sqrt(va + vb)
d = np.mean(a) - np.mean(b)
assert cells[5] == '%+.3f (%+.3f, %+.3f)' % (d, d - half, d + half), (cells[5], d, half)
# Which is better, said both ways: a significant NEAT win is not hidden behind a 'no'.
worst = max(float(cells[7].split('(')[1].rstrip(')')), float(cells[9].split('(')[1].rstrip(')')))
want = ('neither (not significant)' if worst >= 0.05 else
        'NEAT-M' if np.mean(a) > np.mean(b) else 'NEAT')
assert row.rstrip().endswith('| %s |' % want), (row, want)
"
check "Holm's correction: the k-th smallest of m times m - k + 1, kept monotone" bash -c \
    "cd '$src/analysis' && python3 -c \"
import comparisons as c
got = c.holm([0.01, 0.04, 0.03, None])
assert [round(p, 12) if p is not None else None for p in got] == [0.03, 0.06, 0.06, None], got
assert c.holm([0.5, 0.9]) == [1.0, 1.0]
\""
check "the champion's sensors are counted by type, a later type named (not taken for US)" bash -c \
    "cd '$src/analysis' && python3 -c \"
import figure2 as f
s = [{'type': 'ir'}, {'type': 'light'}, {'type': 'ultrasonic'}, {'type': 'light'}]
assert f.sensor_counts(s) == '1 IR + 1 US + 2 light', f.sensor_counts(s)
assert f.sensor_counts([]) == '0 IR + 0 US'
\""
check "curves.py runs" python3 "$src/analysis/curves.py" "$tmp/env1" "$tmp/env3" --out "$tmp/fig"
check "curves.py wrote the figure" test -s "$tmp/fig/curves.png"
check "a folder that is not a results folder is refused" bash -c \
    "! python3 '$src/analysis/figure2.py' '$tmp' --out '$tmp/x' 2>&1 | grep -q 'not a neatm results folder' && exit 1;
     ! python3 '$src/analysis/figure2.py' '$tmp' --out '$tmp/x' >/dev/null 2>&1"

# A single run a method: the t-tests have nothing to test.
cat >"$tmp/single.spec" <<EOF2
include: $tmp/env1.spec
runs: 1
EOF2
check "a real run of one run a method" "$neatm" run "$tmp/single.spec" --out "$tmp/single" --quiet

# neatm report: every file, from two environments and the single run.
check "neatm report runs" "$neatm" report "$tmp/env1" "$tmp/env3" "$tmp/single" --out "$tmp/report"
for f in figure2.png figure2.svg figure2.pdf curves.png curves.svg curves.pdf table.md \
    best_teams.md generations.csv report.md report.html; do
    check "neatm report wrote $f" test -s "$tmp/report/$f"
done
check "report.html is self-contained: every image inlined, nothing fetched" python3 -c "
import re
page = open('$tmp/report/report.html').read()
sources = re.findall(r'(?:src|href)\s*=\s*[\"\x27]([^\"\x27]*)', page)
assert len(sources) == 2, sources   # Figure 2 and the curves
assert all(s.startswith('data:image/png;base64,') for s in sources), [s[:40] for s in sources]
assert not re.search(r'<(link|script|iframe|object|embed)', page), 'an element that may fetch'
assert 'url(' not in page and '@import' not in page
"
check "report.md: the table's rows, each environment and method, and both t-tests" python3 -c "
text = open('$tmp/report/report.md').read()
rows = [l for l in text.splitlines() if l.startswith('| env ')]
cells = [[c.strip() for c in l.split('|')[1:3]] for l in rows]
methods = [c for c in cells if c[1] in ('NEAT-M', 'NEAT')]
env1 = [['env 1\'s blocks', 'NEAT-M'], ['env 1\'s blocks', 'NEAT']]
env3 = [['env 3\'s blocks', 'NEAT-M'], ['env 3\'s blocks', 'NEAT']]
assert methods == env1 * 2 + env3, methods   # env1 and the single run (also env 1), env3
tests = [c for c in cells if c[1] in ('average', 'maximum')]
assert len(tests) == 6, tests
assert '![' in text and 'not its scale' in text
"
commit=$(sed -n 's/^commit //p' "$tmp/env1/neat/run-00/run.txt")
check "each run.txt names the commit that finished it" test -n "$commit"
check "the report says what made each folder" bash -c "
    grep -qF 'Made by: runs finished by neatm ' '$tmp/report/report.md' &&
    grep -qF ' at commit $commit; spec env1 (fingerprint ' '$tmp/report/report.md' &&
    grep -q 'spec env1 (fingerprint [0-9a-f]\{16\}), seed 1; summary written by commit .*, 20' '$tmp/report/report.md'"
check "a single run says 'n too small', never nan" python3 -c "
text = open('$tmp/report/table.md').read()
assert 'nan' not in text.lower(), text
rows = [l for l in text.splitlines() if l.rstrip().endswith('| n too small |')]
assert len(rows) == 2, text   # the single run's average and maximum
"
check "best teams: each run's best, its generation, body and core-hours, from its files" python3 -c "
import csv, json
text = open('$tmp/report/best_teams.md').read()
assert text.strip() in open('$tmp/report/report.md').read()
names = {'neatm': 'NEAT-M', 'neat': 'NEAT'}
for d in ('env1', 'env3', 'single'):
    s = json.load(open('$tmp/' + d + '/summary.json'))
    threads = int(s['threads']) if int(s['threads']) > 0 else 1
    block = text.split('\\x60$tmp/' + d + '\\x60')[1].split('### ')[0]
    rows = [[c.strip() for c in l.split('|')[1:-1]] for l in block.splitlines() if l.startswith('| NEAT')]
    total = 0.0
    for r in s['records']:
        g = list(csv.DictReader(open('$tmp/%s/%s/run-%02d/generations.csv' % (d, r['method'], r['run']))))
        hours = sum(float(x['generation_seconds']) for x in g) * threads / 3600
        total += hours
        want = [names[r['method']], str(r['run']), '%.3f' % r['best_fitness'],
                '%g%%' % r['best_task_performance'], str(r['best_generation'])]
        row = [x for x in rows if x[:2] == want[:2]]
        assert len(row) == 1 and row[0][:5] == want, (row, want)
        assert row[0][6] == str(r['champion']['hidden_nodes']) and row[0][8] == '%.2f' % hours, row
        n_ir = sum(x['type'] == 'ir' for x in r['champion']['sensors'])
        assert (n_ir == 0) == ('IR (' not in row[0][5]) and ('%d IR (' % n_ir in row[0][5] or n_ir == 0), row
    assert 'Cost: %.1f core-hours for its %d finished runs.' % (total, len(s['records'])) in block, block
    assert 'fittest NEAT-M team' not in block   # not at the paper's scale
"
check "best teams at the paper's scale: the paper's fittest team beside ours" bash -c "
    python3 '$src/analysis/best_teams.py' '$tmp/env1-scaled' --out '$tmp/bt-scaled' >/dev/null &&
    grep -q '^The paper.s fittest NEAT-M team of environment 1: 3 IR and 3 ultrasonic .*; 65% at generation 135. Ours: run [0-9]' '$tmp/bt-scaled/best_teams.md'"
check "the figures show what the issue asks" python3 "$src/tests/analysis_figures.py" "$src" \
    "$tmp/env1" "$tmp/env3" "$tmp/single" "$tmp/report"

# The long table: every generation of every run, with method and run columns.
check "generations.csv: one row per generation of each run, method and run columns" python3 -c "
import csv, json
rows = list(csv.DictReader(open('$tmp/report/generations.csv')))
want = 0
for d in ('env1', 'env3', 'single'):
    s = json.load(open('$tmp/' + d + '/summary.json'))
    want += sum(r['generations'] for r in s['records'])
assert len(rows) == want, (len(rows), want)
assert {'method', 'run', 'generation', 'best_fitness', 'best_so_far_fitness'} <= set(rows[0])
assert {r['method'] for r in rows} == {'neatm', 'neat'}
"
check "results.py: importable, one DataFrame with pandas, else a list of dicts and a message" \
    python3 -c "
import importlib.util, io, sys, contextlib
sys.path.insert(0, '$src/analysis')
import results
folders = ['$tmp/env1', '$tmp/env3']
n = len(results.records(folders))
if importlib.util.find_spec('pandas'):
    df = results.frame(folders)
    assert type(df).__name__ == 'DataFrame' and len(df) == n, type(df)
    assert sorted(df['run'].unique()) == [0, 1, 2] and set(df['method']) == {'neatm', 'neat'}
sys.modules['pandas'] = None   # as if pandas were not installed
err = io.StringIO()
with contextlib.redirect_stderr(err):
    rows = results.frame(folders)
assert isinstance(rows, list) and len(rows) == n and 'pandas is not installed' in err.getvalue()
"
check "results.py --csv writes the long table" python3 "$src/analysis/results.py" "$tmp/env1" \
    --csv "$tmp/long.csv"
check "results.py's CSV is the report's for the same folders" python3 -c "
import csv
a = list(csv.DictReader(open('$tmp/long.csv')))
b = [r for r in csv.DictReader(open('$tmp/report/generations.csv')) if r['folder'] == '$tmp/env1']
assert a == b and a, (len(a), len(b))
"

# Broken input: a clear message naming the problem, a non-zero exit, no report written.
check "neatm report without a folder is a usage error" exits_saying 2 "expects at least one" \
    "$neatm" report
check "neatm report on a folder that is not a results folder" exits_saying 2 \
    "$tmp/summary.json: not a neatm results folder" "$neatm" report "$tmp" --out "$tmp/broken"
cp -r "$tmp/env1" "$tmp/torn"
rm "$tmp/torn/neat/run-01/generations.csv"
check "neatm report on a folder with a run's generations.csv missing" exits_saying 2 \
    "torn/neat/run-01/generations.csv: cannot read" "$neatm" report "$tmp/torn" --out "$tmp/broken"
check "nothing written for broken input" test ! -e "$tmp/broken"
with_python() { # with_python PYTHON COMMAND...: the command with NEATM_PYTHON set
    local p=$1
    shift
    NEATM_PYTHON=$p "$@"
}
check "neatm report with a Python that cannot be run" exits_saying 3 \
    "cannot run NEATM_PYTHON's Python '$tmp/no-python'" \
    with_python "$tmp/no-python" "$neatm" report "$tmp/env1" --out "$tmp/broken"
printf '#!/bin/sh\nexec "%s" -S "$@"\n' "$project_python" >"$tmp/bare-python"
chmod +x "$tmp/bare-python" # -S: no site-packages, so no numpy, scipy or matplotlib
check "neatm report with a Python that lacks the packages names them" exits_saying 3 \
    "lacks numpy, scipy, matplotlib" \
    with_python "$tmp/bare-python" "$neatm" report "$tmp/env1" --out "$tmp/broken"
check "still nothing written" test ! -e "$tmp/broken"
check "a report folder that cannot be made is named, with the reason" exits_saying 1 \
    "cannot write the report to .*summary.json/x: Not a directory" \
    "$neatm" report "$tmp/env1" --out "$tmp/env1/summary.json/x"

# Heterogeneous teams: roles.py against the homogeneous run of the same spec.
check "a real team run (2 roles)" "$neatm" run "$tmp/env1.spec" --set team.roles=2 --out "$tmp/roles2" --quiet
check "roles.py runs" python3 "$src/analysis/roles.py" "$tmp/env1" "$tmp/roles2" --out "$tmp/roles"
for f in roles.png roles.svg table.md; do
    check "roles.py wrote $f" test -s "$tmp/roles/$f"
done
check "roles.py's table has the runs' best fitness over the run" python3 -c "
import json
import numpy as np
cells = {}
for l in open('$tmp/roles/table.md'):
    if l.startswith('| best fitness over the run |'):
        cells = [c.strip() for c in l.split('|')[2:-1]]
for k, folder in enumerate(['env1', 'roles2']):
    s = json.load(open('$tmp/' + folder + '/summary.json'))
    best = [r['best_fitness'] for r in s['records'] if r['method'] == 'neatm']
    assert cells[k] == '%.4g (%.4g)' % (np.median(best), np.mean(best)), (cells, best)
assert '2 roles' in open('$tmp/roles/table.md').readline()
"
check "best teams of a team of 2 roles: each role's body, hidden nodes and links" python3 -c "
import json, subprocess, sys
subprocess.run([sys.executable, '$src/analysis/best_teams.py', '$tmp/roles2', '--out', '$tmp/bt-roles'],
               check=True, stdout=subprocess.DEVNULL)
text = open('$tmp/bt-roles/best_teams.md').read()
s = json.load(open('$tmp/roles2/summary.json'))
for r in s['records']:
    name = {'neatm': 'NEAT-M', 'neat': 'NEAT'}[r['method']]
    row = [[c.strip() for c in l.split('|')[1:-1]] for l in text.splitlines()
           if l.startswith('| %s | %d |' % (name, r['run']))][0]
    team = r['team']
    assert len(team) == 2, r
    roles = row[5].split('; ')
    assert [x.split(': ')[0] for x in roles] == ['role 0', 'role 1'], row
    for k, m in enumerate(team):
        n_ir = sum(x['type'] == 'ir' for x in m['sensors'])
        assert ('%d IR (' % n_ir in roles[k]) == (n_ir > 0), (k, row)
    assert row[6] == ' / '.join(str(m['hidden_nodes']) for m in team), row
    assert row[7] == ' / '.join(str(m['connections']) for m in team), row
"
check "neatm report on a homogeneous and a 2-role folder: one generations.csv, every column" python3 -c "
import csv, subprocess
subprocess.run(['$neatm', 'report', '$tmp/env1', '$tmp/roles2', '--out', '$tmp/report-mixed'], check=True,
               stdout=subprocess.DEVNULL)
rows = list(csv.DictReader(open('$tmp/report-mixed/generations.csv')))
assert {r['folder'] for r in rows} == {'$tmp/env1', '$tmp/roles2'}, rows[:1]
assert all(r['role1_best_fitness'] != '' for r in rows if r['folder'] == '$tmp/roles2'), rows[-1]
assert all(r['role1_best_fitness'] == '' for r in rows if r['folder'] == '$tmp/env1'), rows[0]
"
# threads 0 (every core) in a spec.resolved.yaml: the cores the run had, as its summary.json
# says (neatm_spec_threads), not one.
cp -r "$tmp/env1" "$tmp/env1-threads0"
sed -i 's/^threads: .*/threads: 0/' "$tmp/env1-threads0/spec.resolved.yaml"
sed -i 's/^  "threads": .*/  "threads": 3,/' "$tmp/env1-threads0/summary.json"
# Generations of 20 minutes each, so that the hours differ in the table's two decimals.
for f in "$tmp"/env1-threads0/*/run-*/generations.csv; do
    python3 -c "
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
k = rows[0].index('generation_seconds')
for r in rows[1:]:
    r[k] = '1200.000000'
csv.writer(open(sys.argv[1], 'w', newline=''), lineterminator='\\n').writerows(rows)
" "$f"
done
check "best teams: threads 0 counts the run's cores from summary.json" python3 -c "
import csv, json, subprocess, sys
subprocess.run([sys.executable, '$src/analysis/best_teams.py', '$tmp/env1-threads0', '--out',
                '$tmp/bt-threads0'], check=True, stdout=subprocess.DEVNULL)
text = open('$tmp/bt-threads0/best_teams.md').read()
s = json.load(open('$tmp/env1-threads0/summary.json'))
for r in s['records']:
    g = csv.DictReader(open('$tmp/env1-threads0/%s/run-%02d/generations.csv' % (r['method'], r['run'])))
    hours = sum(float(x['generation_seconds']) for x in g) * 3 / 3600
    name = {'neatm': 'NEAT-M', 'neat': 'NEAT'}[r['method']]
    row = [l for l in text.splitlines() if l.startswith('| %s | %d |' % (name, r['run']))][0]
    assert row.split('|')[-2].strip() == '%.2f' % hours, (row, hours)
"

# Two readings of the model (issue 20): profiles.py on the paper-text run and one of the
# authors' code's profile at the same small scale.
cat >"$tmp/orig1.spec" <<EOF2
include: $src/specs/original/table2_env1.spec
runs: 3
generations: 3
epochs: 2
stop_at_fitness: 0
sim:
  steps: 150
  max_step: 0.013
neat:
  population: 8
EOF2
check "a real run of the authors' code's profile" "$neatm" run "$tmp/orig1.spec" --out "$tmp/orig1" --quiet
check "profiles.py runs" python3 "$src/analysis/profiles.py" "$tmp/env1" "$tmp/orig1" --out "$tmp/prof"
cp "$tmp/out" "$tmp/profiles.out"
for f in profiles.md profiles.png profiles.svg profiles.pdf; do
    check "profiles.py wrote $f" test -s "$tmp/prof/$f"
done
check "profiles.md: each reading's runs and means are the runs', its tests are compare's" python3 -c "
import json, sys
sys.path.insert(0, '$src/analysis')
import numpy as np
import comparisons as st
text = open('$tmp/prof/profiles.md').read()
assert text == open('$tmp/profiles.out').read()
names = {'neatm': 'NEAT-M', 'neat': 'NEAT'}
for folder, reading in (('env1', \"the paper's words\"), ('orig1', \"the authors' code\")):
    s = json.load(open('$tmp/' + folder + '/summary.json'))
    for m in ('neatm', 'neat'):
        rec = [r for r in s['records'] if r['method'] == m]
        best = np.array([r['best_fitness'] for r in rec])
        row = '| %s | %s | %d | %.3f | %.3f | %.3f |' % (reading, names[m], len(rec),
            np.mean([r['final_mean_fitness'] for r in rec]), best.mean(), best.max())
        assert row in text, (row, text)
    a = [r['best_fitness'] for r in s['records'] if r['method'] == 'neatm']
    b = [r['best_fitness'] for r in s['records'] if r['method'] == 'neat']
    c = st.compare(a, b)
    assert ('| %s | maximum |' % reading) in text
    if c['ci'] is not None:
        assert '%+.3f (%+.3f, %+.3f)' % (c['diff'], c['ci'][0], c['ci'][1]) in text
assert '**The answer**' in text and \"Under the paper's words:\" in text and \"Under the authors' code:\" in text
"
check "the original profile's runs evaluated fewer genomes (kept elites)" python3 -c "
import json
s = json.load(open('$tmp/orig1/summary.json'))
assert all(r['evaluations'] < 3 * 8 for r in s['records']), [r['evaluations'] for r in s['records']]
t = json.load(open('$tmp/env1/summary.json'))
assert all(r['evaluations'] == 3 * 8 for r in t['records'])
"
check "profiles.py refuses two environments, naming both mixes" exits_saying 2 \
    "different block mixes" python3 "$src/analysis/profiles.py" "$tmp/env1" "$tmp/env3" --out "$tmp/prof-bad"
check "one reading with one method: its tests say n too small" bash -c \
    "python3 '$src/analysis/profiles.py' '$tmp/env1' '$tmp/neatm-only' --out '$tmp/prof-one' >/dev/null &&
     grep -q 'cannot be judged yet (n too small' '$tmp/prof-one/profiles.md'"

finish
