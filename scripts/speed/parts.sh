#!/usr/bin/env bash
# Where a robot-step's time goes, part by part:
#   scripts/speed/parts.sh [REF] [--cases "CASE ..."] [--rounds N]
# builds REF (default HEAD) with parts.patch applied (in a temporary worktree, release), then
# runs `neatm bench --case CASE --seconds 0 --threads 1` once plain and once for each part with
# NEATM_PART=PART, which makes the simulator do that part twice and throw the second result
# away: the trajectories, and so all other work, stay the same, and the extra CPU time is the
# part's cost. Prints, per case, the CPU milliseconds (the best of N interleaved rounds, default
# 5: CPU time, not wall time, so that a shared machine's load matters less) and each part's
# share of the plain run. "sense" holds the sensing parts listed after it; the others do not
# overlap, and all of them together are not the whole run: the rest of the step, the bench's
# setup and its network-rate loop are no part.
set -euo pipefail
cd "$(dirname "$0")/../.."
ref=HEAD
cases="env1_fixed env1_start_bodies env1_evolved env1_largest"
rounds=5
while [ $# -gt 0 ]; do
    case $1 in
        --cases) cases=$2; shift 2 ;;
        --rounds) rounds=$2; shift 2 ;;
        -*) echo "parts.sh: unknown option '$1'" >&2; exit 2 ;;
        *) ref=$1; shift ;;
    esac
done
git rev-parse --verify -q "$ref^{commit}" >/dev/null || { echo "parts.sh: no commit '$ref'" >&2; exit 2; }

. scripts/build_ref.sh
ref_worktree "$ref"
git -C "$work/ref" apply "$PWD/scripts/speed/parts.patch" ||
    { echo "parts.sh: scripts/speed/parts.patch does not apply to $ref: update it" >&2; exit 1; }
echo "parts.sh: building $ref with the parts patch" >&2
release_build "$work/ref" "$work/build"

python3 - "$work/build/cli/neatm" "$rounds" $cases <<'EOF'
import os, resource, subprocess, sys

binary, rounds, cases = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
parts = ["sense", "gather", "sort", "wide_cones", "narrow_cones", "walls", "grid_query",
         "network", "motion", "sweep"]

def cpu_ms(case, part):
    env = dict(os.environ)
    env.pop("NEATM_PART", None)
    if part:
        env["NEATM_PART"] = part
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, "bench", "--case", case, "--seconds", "0", "--threads", "1"],
                   env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return 1000.0 * ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))

for case in cases:
    best = {}
    for _ in range(rounds):
        for part in [None] + parts:
            t = cpu_ms(case, part)
            best[part] = min(best.get(part, t), t)
    base = best[None]
    print(f"{case}: {base:.0f} ms CPU (best of {rounds})")
    for part in parts:
        extra = best[part] - base
        print(f"  {part:<13} {extra:6.0f} ms  {100.0 * extra / base:5.1f}%")
EOF
