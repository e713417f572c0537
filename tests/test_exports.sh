#!/usr/bin/env bash
# Only the public API leaves libneatm.so: every symbol it exports is a function the headers
# of include/neatm declare NEATM_API, and every such function is exported. An internal one
# that leaks (a missing `static`, the build's hidden visibility gone) fails here.
# Usage: test_exports.sh LIBNEATM.so SOURCE_ROOT
set -u
so=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/lib.sh"

nm -D --defined-only "$so" | awk '{print $3}' | sort -u >"$tmp/exported"
# The name before the first '(' of each NEATM_API declaration (they may span lines).
ls "$root"/include/neatm/*.h | grep -v /export.h | xargs cat | tr '\n' ' ' | grep -o 'NEATM_API [^(;]*(' |
    sed 's/($//; s/.*[ *]//' | sort -u >"$tmp/declared"

check "the library exports something" test -s "$tmp/exported"
check "the headers declare NEATM_API functions" test -s "$tmp/declared"
check "no internal symbol is exported" bash -c "comm -23 '$tmp/exported' '$tmp/declared' | tee /dev/stderr | grep -q . && exit 1 || exit 0"
check "every public function is exported" bash -c "comm -13 '$tmp/exported' '$tmp/declared' | tee /dev/stderr | grep -q . && exit 1 || exit 0"
# The library never prints to the terminal nor ends the process itself (issue 23): out of
# memory goes to the caller's hook (neatm/memory.h; a trap if there is none), every refusal
# to the caller's neatm_status, MPI's last words to its abort hook. The files a caller names
# are written through one vfprintf (lib/util.c, neatm_fprintf), fputs and fwrite.
nm -D -u "$so" | awk '{print $2}' | sed 's/@.*//' | sort -u >"$tmp/imported"
check "the library calls no printf, fprintf, puts, perror, abort, exit, nor names stdout or stderr" bash -c \
    "grep -xE 'printf|fprintf|puts|putchar|perror|abort|exit|_exit|stdout|stderr|vprintf|__printf_chk|__fprintf_chk' '$tmp/imported' | tee /dev/stderr | grep -q . && exit 1 || exit 0"
finish
