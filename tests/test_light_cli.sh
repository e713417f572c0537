#!/usr/bin/env bash
# The light sensor through the neatm command (docs/model.md 3.13): `neatm help spec` lists its
# keys, a NEAT-M run of specs/light.spec evolves it, and inspect, replay --html and report show
# it; an earlier (format 1) champion still loads beside it.
set -u
neatm=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"

"$neatm" help spec >"$tmp/help"
for key in neatm.start_light neatm.add_light neatm.light_weight_sigma; do
    check "neatm help spec lists $key" grep -q "^  $key = " "$tmp/help"
done
d=$tmp/light
check "a NEAT-M run with light sensors" "$neatm" run "$src/specs/light.spec" --generations 3 \
    --set neat.population=8 --set sim.steps=300 --quiet --threads 1 --out "$d"
csv=$d/neatm/run-00/generations.csv
check "generations.csv has the light columns after the paper's" \
    grep -q ",best_ultrasonic_range,best_light_sensors,mean_light_sensors,best_light_fov,best_light_range," "$csv"
champion=$d/neatm/run-00/champion.genome
check "its champion is a format 2 genome naming its light type" \
    bash -c "head -1 '$champion' | grep -qx 'neatm-genome 2' && grep -q '^type name=light fov=' '$champion'"
check "neatm inspect shows the light type" bash -c "'$neatm' inspect '$champion' | grep -q '^  light: FOV'"
check "neatm replay --html draws it (its name and colour in the page)" \
    bash -c "'$neatm' replay '$champion' --spec '$d/spec.resolved.yaml' --html '$tmp/light.html' >/dev/null && grep -q '\"light\"' '$tmp/light.html' && grep -q '#9467bd' '$tmp/light.html'"
check "neatm report shows it (its columns in the report's generations.csv)" \
    bash -c "'$neatm' report '$d' --out '$tmp/report' >/dev/null 2>&1 && head -1 '$tmp/report/generations.csv' | grep -q best_light_sensors"
check "an earlier (format 1) champion still loads" \
    "$neatm" inspect "$src/docs/results/energy/off/neatm/run-01/champion.genome"
finish
