#!/usr/bin/env bash
# Speed of the working tree against a reference commit, side by side in one go, so that the
# ratios are taken on one machine in one state of load:
#   scripts/bench_compare.sh REF [--seconds S] [--generations G] [--threads T] [--repeats R]
#                                [--no-run]
# builds REF (in a temporary worktree) and the working tree (release), runs both benches
# (single thread and all threads), then each case alone on one thread, one lifetime
# (--seconds 0), the two builds in turn R times (default 5), keeping each build's best CPU-time
# rate of all and of simulated robot-steps (the fairest ratio on a shared, noisy machine), then
# one short paper-scale run of each method
# (specs/table2_env1.spec --only METHOD:0 --generations G, T threads) with each build, and
# prints every rate with the ratio new / ref. Cases the reference does not have print "-".
# A bench case is the same work in both only if the simulator's model did not change between
# them (neatm_default_sim_def); to measure a pure speed-up across a model change, compare the
# commit before it.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/bench_compare.sh REF [--seconds S] [--generations G] [--threads T] [--no-run]" >&2; exit 2; }
ref=$1
shift
seconds=2 generations=2 threads=2 paper_runs=1 repeats=5
while [ $# -gt 0 ]; do
    case $1 in
        --seconds) seconds=$2; shift 2 ;;
        --generations) generations=$2; shift 2 ;;
        --threads) threads=$2; shift 2 ;;
        --repeats) repeats=$2; shift 2 ;;
        --no-run) paper_runs=0; shift ;;
        *) echo "bench_compare: unknown option '$1'" >&2; exit 2 ;;
    esac
done
git rev-parse --verify -q "$ref^{commit}" >/dev/null || { echo "bench_compare: no commit '$ref'" >&2; exit 2; }

echo "bench_compare: building $ref and the working tree" >&2
. scripts/build_ref.sh
ref_worktree "$ref"
release_build "$work/ref" "$work/ref/build"
release_build . "$work/new"
ref_bin=$work/ref/build/cli/neatm
new_bin=$work/new/cli/neatm

echo "bench_compare: benches ($seconds s a case)" >&2
"$ref_bin" bench --seconds "$seconds" --threads "$threads" 2>/dev/null >"$work/ref.json"
"$new_bin" bench --seconds "$seconds" --threads "$threads" 2>/dev/null >"$work/new.json"

# Each case alone, one lifetime, the builds interleaved: new.json's cases, one JSON object a
# line per run in best.jsonl.
echo "bench_compare: each case $repeats times a build, interleaved" >&2
: >"$work/best.jsonl"
for case in $(python3 -c "import json,sys; print(' '.join(k for k, v in json.load(open(sys.argv[1])).items() if isinstance(v, dict)))" "$work/new.json"); do
    for _ in $(seq "$repeats"); do
        for build in ref new; do
            bin=$ref_bin
            [ $build = new ] && bin=$new_bin
            "$bin" bench --case "$case" --seconds 0 --threads 1 2>/dev/null |
                python3 -c "import json,sys; d=json.load(sys.stdin); print(json.dumps({'build': sys.argv[1], 'case': sys.argv[2], **d[sys.argv[2]]}))" "$build" "$case" >>"$work/best.jsonl" || true
        done
    done
done

# Wall seconds of one generation: the median of generation_seconds over the run's rows. Each
# build runs its own tree's spec (a newer spec may have keys an older build does not know), so
# across a change of the model the two generations are not the same work: say so when quoting.
paper_generation() {
    local bin=$1 specs=$2 method=$3 out=$4
    "$bin" run "$specs/table2_env1.spec" --only "$method:0" --generations "$generations" \
        --threads "$threads" --out "$out" --quiet >/dev/null 2>&1 ||
        { echo "bench_compare: $bin could not run $specs/table2_env1.spec" >&2; return 1; }
    python3 - "$out/$method/run-00/generations.csv" <<'EOF'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(statistics.median(float(r["generation_seconds"]) for r in rows))
EOF
}
: >"$work/paper.txt"
if [ "$paper_runs" -eq 1 ]; then
    for method in neat neatm; do
        echo "bench_compare: paper-scale $method generation, $generations generations" >&2
        r=$(paper_generation "$ref_bin" "$work/ref/specs" "$method" "$work/ref-$method")
        n=$(paper_generation "$new_bin" specs "$method" "$work/new-$method")
        echo "$method $r $n" >>"$work/paper.txt"
    done
fi

python3 - "$ref" "$work/ref.json" "$work/new.json" "$work/paper.txt" "$threads" "$work/best.jsonl" "$repeats" <<'EOF'
import json, sys
ref_name, ref_path, new_path, paper_path, threads, best_path, repeats = sys.argv[1:]
ref, new = json.load(open(ref_path)), json.load(open(new_path))
print(f"{'case':<20} {'ref M/s':>9} {'new M/s':>9} {'new/ref':>8}   "
      f"{'ref ' + threads + 'T':>9} {'new ' + threads + 'T':>9} {'new/ref':>8} {'new ' + threads + 'T/1T':>9}")
for name, n in new.items():
    if not isinstance(n, dict):
        continue
    r = ref.get(name)
    one, allt = n["robot_steps_per_second"] / 1e6, n["robot_steps_per_second_all_threads"] / 1e6
    if r:
        r1, ra = r["robot_steps_per_second"] / 1e6, r["robot_steps_per_second_all_threads"] / 1e6
        print(f"{name:<20} {r1:9.2f} {one:9.2f} {one / r1:8.2f}x  {ra:9.2f} {allt:9.2f} {allt / ra:8.2f}x {allt / one:9.2f}")
    else:
        print(f"{name:<20} {'-':>9} {one:9.2f} {'-':>8}   {'-':>9} {allt:9.2f} {'-':>8} {allt / one:9.2f}")
# The same single-thread work per second of CPU time, which leaves out the time the thread
# waited for a core (not the slowdown from other work beside it); a reference from before the
# field was added prints "-".
print("one thread, robot-steps per CPU second:")
for name, n in new.items():
    if isinstance(n, dict) and "robot_steps_per_cpu_second" in n:
        r = ref.get(name) or {}
        nc = n["robot_steps_per_cpu_second"] / 1e6
        if "robot_steps_per_cpu_second" in r:
            rc = r["robot_steps_per_cpu_second"] / 1e6
            print(f"{name:<20} {rc:9.2f} {nc:9.2f} {nc / rc:8.2f}x")
        else:
            print(f"{name:<20} {'-':>9} {nc:9.2f} {'-':>8}")
# Best of the interleaved runs, CPU time: all robot-steps and the simulated ones (a reference
# from before the field was added prints "-" for those).
best = {}
for line in open(best_path):
    d = json.loads(line)
    for key in ("robot_steps_per_cpu_second", "simulated_robot_steps_per_cpu_second"):
        if key in d:
            k = (d["case"], d["build"], key)
            best[k] = max(best.get(k, 0.0), d[key] / 1e6)
print(f"one lifetime each, best of {repeats}, builds interleaved, M robot-steps per CPU second:")
print(f"{'case':<20} {'ref all':>9} {'new all':>9} {'new/ref':>8}   {'ref sim':>9} {'new sim':>9} {'new/ref':>8}")
for name in [k for k, v in new.items() if isinstance(v, dict)]:
    cells = []
    for key in ("robot_steps_per_cpu_second", "simulated_robot_steps_per_cpu_second"):
        r, n = best.get((name, "ref", key)), best.get((name, "new", key))
        cells.append(f"{r:9.3f}" if r else f"{'-':>9}")
        cells.append(f"{n:9.3f}" if n else f"{'-':>9}")
        cells.append(f"{n / r:7.2f}x" if r and n else f"{'-':>8}")
    print(f"{name:<20} {cells[0]} {cells[1]} {cells[2]}   {cells[3]} {cells[4]} {cells[5]}")
r, n = ref["network_activations_per_second"] / 1e6, new["network_activations_per_second"] / 1e6
print(f"{'network activations':<20} {r:9.2f} {n:9.2f} {n / r:8.2f}x")
fixed = new["env1_fixed"]["robot_steps_per_second"]
for name in ("env1_largest", "env1_start_bodies", "env1_evolved", "swarm_2000"):
    if name in new:
        print(f"  {name} / env1_fixed (new, one thread): {new[name]['robot_steps_per_second'] / fixed:.2f}")
for line in open(paper_path):
    method, rs, ns = line.split()
    rs, ns = float(rs), float(ns)
    print(f"paper-scale generation, {method:<5} ({threads} threads): ref {rs:7.2f} s, new {ns:7.2f} s, {rs / ns:5.2f}x faster")
EOF
