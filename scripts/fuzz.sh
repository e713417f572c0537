#!/usr/bin/env bash
# Fuzz the readers of every file neatm takes (spec, genome, checkpoint) and the spec value
# syntax as --set takes it (expr) with libFuzzer under ASan + UBSan, each for SECONDS (default
# 60), starting from the corpora in fuzz/corpus/. Inputs go up to 16 MiB, the spec size limit.
# The genome harness also checks that whatever the reader accepts holds the whole-genome
# invariants (it compiles and activates safely with its stated sizes); see fuzz/fuzz_genome.c.
# Every target runs even if one fails; crashing inputs land in build-fuzz/artifacts/TARGET/, and
# the script exits non-zero naming the targets that found something.
#   scripts/fuzz.sh [SECONDS] [spec|expr|genome|checkpoint ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(spec expr genome checkpoint)
command -v clang >/dev/null || { echo "fuzz: needs clang (apt-get install clang)"; exit 1; }
out=build-fuzz
mkdir -p "$out"
flags=(-std=c99 -D_XOPEN_SOURCE=700 -g -O1 -ffp-contract=off -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -Wno-unknown-pragmas -Iinclude -Ilib)
found=()
for t in "${targets[@]}"; do
    clang "${flags[@]}" "fuzz/fuzz_$t.c" lib/*.c -lyaml -lm -o "$out/fuzz_$t"
    mkdir -p "$out/corpus_$t" "$out/artifacts/$t"
    # -len_control=0: long inputs from the start, not only after a long while. -timeout=60: a
    # 16 MiB spec of two million keys takes some 30 s under the sanitizers and coverage hooks.
    options=(-max_total_time="$seconds" -max_len=16777216 -len_control=0 -timeout=60
             -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/artifacts/$t/")
    # The genome dictionary serves the checkpoint too: its genomes are in the same format.
    case $t in genome | checkpoint) options+=(-dict=fuzz/genome.dict) ;; esac
    echo "fuzz: $t for ${seconds}s"
    # New inputs go to a scratch corpus; the committed seeds stay as they are.
    if ! "$out/fuzz_$t" "${options[@]}" "$out/corpus_$t" "fuzz/corpus/$t" >"$out/fuzz_$t.log" 2>&1; then
        found+=("$t")
    fi
    tail -n 14 "$out/fuzz_$t.log"
done
if [ ${#found[@]} -gt 0 ]; then
    echo "fuzz: found something in: ${found[*]} (inputs in $out/artifacts/, logs in $out/)"
    exit 1
fi
echo "fuzz: nothing found"
