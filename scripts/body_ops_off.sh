#!/usr/bin/env bash
# A diagnostic beside the reproduction (docs/results/README.md): NEAT-M in environment 3 at the
# reproduction's scale with every body operator off (position, FOV/range and sensor number
# mutations at 0), runs 0 to 3: the same seeds, so each run pairs with the reproduction's run
# of the same number. Then the mean and best fitness at generations 0, 10 and 19 of both.
#   scripts/body_ops_off.sh [OUT]     (default results/body_ops_off; docs/ only when asked:
#                                     docs/results/runs/env3_no_body_ops remakes the committed)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/body_ops_off}
neatm=${NEATM:-build/cli/neatm}
for r in 0 1 2 3; do
    "$neatm" run specs/table2_env3.spec --only "neatm:$r" --runs 10 --generations 20 \
        --set neat.population=100 --set epochs=2 --set sim.steps=3000 \
        --set neatm.position_mutation=0 --set neatm.fov_range_mutation=0 \
        --set neatm.number_mutation=0 --out "$out" --resume --quiet
done
python3 - "$out" docs/results/runs/env3 <<'PY'
import csv, statistics, sys
for label, base in (("body operators off", sys.argv[1]), ("reproduction", sys.argv[2])):
    rows = [list(csv.DictReader(open(f"{base}/neatm/run-{r:02d}/generations.csv"))) for r in range(4)]
    for g in (0, 10, 19):
        mean = statistics.mean(float(x[g]["mean_fitness"]) for x in rows)
        best = statistics.mean(float(x[g]["best_fitness"]) for x in rows)
        print(f"{label}, generation {g}: mean fitness {mean:.3f}, best {best:.3f}")
PY
