#!/usr/bin/env bash
# NEAT's own released C++ code (Stanley's NEAT 1.2.1) on its own benchmarks, as the peer of
# docs/results/pole/README.md: it is not part of this repository (fetch a copy of it; we read
# the one committed as "Check-in original NEAT C++ code", e1626a9, of
# github.com/adityarawal/evolving-complexity) and is built here unchanged, in a scratch
# folder, with the flags a current g++ needs for its 2007 C++.
#   scripts/neat_cpp_peer.sh NEAT_SRC TASK RUNS OUT
# TASK: nonmarkov (p2nv.ne, pole2startgenes2), markov (pole2_markov.ne, pole2startgenes1) or
# xor (test.ne, xorstartgenes); its parameter file as shipped but num_runs. NEAT seeds its
# random numbers from the clock (neatmain.cpp), so runs are not repeatable. The pole tasks run
# in one process; XOR runs one process a run, each started in a new second and cut off after
# 60 s (NEAT's XOR run can hang: one did here for 10 minutes). OUT gets the filtered log
# (log.txt) and analysis/neat_cpp_log.py's summary (summary.txt).
set -euo pipefail
src=$(cd "$1" && pwd)
task=$2
runs=$3
out=$4
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
build=$(mktemp -d)
trap 'rm -rf "$build"' EXIT
cp "$src"/*.cpp "$src"/*.h "$src"/*.ne "$src"/*startgenes* "$build/"
(cd "$build" && g++ -O2 -w -fpermissive -std=gnu++98 -o neat ./*.cpp)
case $task in
nonmarkov) choice=3 params=p2nv.ne ;;
markov) choice=2 params=pole2_markov.ne ;;
xor) choice=4 params=test.ne ;;
*) echo "neat_cpp_peer: TASK is nonmarkov, markov or xor" >&2; exit 2 ;;
esac
keep='^RUN #|^Epoch|Number of Species|Champ fitness|champ wins|Winner evals|^Evals|^Nodes:|^Genes:|^Failures|^Average|^[0-9]+$'
cd "$build"
if [ "$task" = xor ]; then
    sed 's/^num_runs .*/num_runs 1/' "$params" >run.ne
    : >"$out/log.txt"
    for ((r = 0; r < runs; r++)); do
        sleep 1 # a new second, a new seed
        echo "RUN #$r" >>"$out/log.txt"
        echo 4 | timeout 60 ./neat run.ne 2>&1 | grep -a -E "$keep" >>"$out/log.txt" || true
    done
else
    sed "s/^num_runs .*/num_runs $runs/" "$params" >run.ne
    echo "$choice" | ./neat run.ne 2>&1 | grep -a -E "$keep" >"$out/log.txt" || true
fi
python3 "$here/analysis/neat_cpp_log.py" "$task" "$out/log.txt" | tee "$out/summary.txt"
