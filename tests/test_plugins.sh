#!/usr/bin/env bash
# Tasks as plugins: examples/own_task.c built as own_task.so, loaded into the neatm command by
# NEATM_PLUGINS and by --plugin, so that run, summarize, replay, inspect, report, show and
# help spec all work on its spec and its results folder; and plugins that cannot load
# refused, naming the file and the reason, with nothing written.
# Usage: test_plugins.sh NEATM OWN_TASK.so NO_ENTRY.so OTHER_NEATM.so SOURCE_ROOT
set -u
neatm=$1
plugin=$2
no_entry=$3
other_neatm=$4
root=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/lib.sh"
use_project_python "$root" numpy scipy matplotlib
spec=$root/examples/own_task.spec
out=$tmp/majority
champion=$out/neat/run-00/champion.genome

check "without the plugin the task is unknown" exits_saying 2 "'majority' is not a valid value for task" \
    "$neatm" show "$spec"
export NEATM_PLUGINS=$plugin
check "NEATM_PLUGINS: run of the example task's spec" \
    "$neatm" run "$spec" --out "$out" --generations 4 --quiet
check "its generations.csv has the task's own columns" \
    grep -q ",best_cases_right,mean_score," "$out/neat/run-01/generations.csv"
rm -f "$out/summary.json"
check "summarize" "$neatm" summarize "$out"
check "the summary names the task and has its own field" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['task'] == 'majority' and s['majority_bits'] == 3 and s['runs'] == 2, s
" "$out/summary.json"
check "replay, through the task's replay hook" bash -c "'$neatm' replay '$champion' >'$tmp/replay.out'"
check "the replay gives the recorded fitness" grep -q "recorded fitness .*: the same" "$tmp/replay.out"
check "inspect" "$neatm" inspect "$champion"
check "report" "$neatm" report "$out" --out "$tmp/report"
for f in report.html report.md table.md generations.csv curves.png; do
    check "report wrote $f" test -s "$tmp/report/$f"
done
check "the report's table has the task's runs" grep -q "| neat | 2 |" "$tmp/report/table.md"
check "the report says how many generations its runs have (no summary key for them)" \
    grep -q "; 4 generations\\." "$tmp/report/report.md"
check "help spec lists the plugin's keys" bash -c "'$neatm' help spec | grep -q '^  majority.bits = 3'"
unset NEATM_PLUGINS

check "--plugin FILE: summarize" "$neatm" summarize "$out" --plugin "$plugin"
check "--plugin=FILE before the command: replay" "$neatm" --plugin="$plugin" replay "$champion"
check "a plugin named twice registers its task once" env NEATM_PLUGINS="$plugin:" \
    "$neatm" show "$spec" --plugin "$plugin"
(cd "$(dirname "$plugin")" && check "a bare file name is the file in this folder" \
    "$neatm" show "$spec" --plugin "$(basename "$plugin")")

# Refusals: exit 2, the plugin and the reason named, nothing written.
check "a missing plugin file" exits_saying 2 "cannot load plugin $tmp/none.so: .*No such file" \
    "$neatm" run "$spec" --out "$tmp/refused" --plugin "$tmp/none.so"
check "a file that is not a shared object" exits_saying 2 "cannot load plugin $spec: " \
    "$neatm" run "$spec" --out "$tmp/refused" --plugin "$spec"
check "a shared object without the entry point" \
    exits_saying 2 "plugin $no_entry has no entry point neatm_plugin_init" \
    "$neatm" run "$spec" --out "$tmp/refused" --plugin "$no_entry"
check "a task of another neatm's task.h" exits_saying 2 \
    "plugin $other_neatm refused to load: task old_task: its struct is [0-9]* bytes, version 1, but this neatm .* takes [0-9]* bytes, version 2" \
    "$neatm" run "$spec" --out "$tmp/refused" --plugin "$other_neatm"
check "a bad plugin in NEATM_PLUGINS is named with the variable" exits_saying 2 "from NEATM_PLUGINS=$plugin:$no_entry" \
    env NEATM_PLUGINS="$plugin:$no_entry" "$neatm" run "$spec" --out "$tmp/refused"
check "--plugin without a file" exits_saying 2 "plugin needs a shared object file" \
    "$neatm" summarize "$out" --plugin
check "no results folder after a refused plugin" test ! -e "$tmp/refused"

# A task without a replay hook (xor): replay says so and exits 2, since nothing checked the
# recorded fitness; inspect and summarize need none.
check "an xor run" "$neatm" run "$root/specs/xor.spec" --out "$tmp/xor" --runs 1 --generations 2 --quiet
check "replay of a task without a replay hook is refused, saying why" \
    exits_saying 2 "champion.genome: task xor has no replay hook" "$neatm" replay "$tmp/xor/neat/run-00/champion.genome"
check "inspect of its genome" "$neatm" inspect "$tmp/xor/neat/run-00/champion.genome"
finish
