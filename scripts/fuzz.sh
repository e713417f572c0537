#!/usr/bin/env bash
# Fuzz the readers of every file neatm takes (spec, genome, checkpoint) with libFuzzer under
# ASan + UBSan, each for SECONDS (default 60), starting from the corpora in fuzz/corpus/.
#   scripts/fuzz.sh [SECONDS] [spec|genome|checkpoint ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(spec genome checkpoint)
command -v clang >/dev/null || { echo "fuzz: needs clang (apt-get install clang)"; exit 1; }
out=build-fuzz
mkdir -p "$out"
flags=(-std=c99 -D_XOPEN_SOURCE=700 -g -O1 -ffp-contract=off -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -Wno-unknown-pragmas -Iinclude -Ilib)
for t in "${targets[@]}"; do
    clang "${flags[@]}" "fuzz/fuzz_$t.c" lib/*.c -lyaml -lm -o "$out/fuzz_$t"
    mkdir -p "$out/corpus_$t"
    echo "fuzz: $t for ${seconds}s"
    # New inputs go to a scratch corpus; the committed seeds stay as they are.
    "$out/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "$out/corpus_$t" "fuzz/corpus/$t" 2>&1 | tail -n 14
done
