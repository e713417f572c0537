#!/usr/bin/env bash
# What a user reads: every spec key explained (neatm help spec, docs/spec.md, neatm-spec(5)),
# the man page neatm(1), and the top-level help naming every option of every command.
set -u
neatm=$1
src=$2
man1=$3
man5=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"

# The keys as `neatm show` writes them (independent of the reference's code): "a.b" paths.
keys_of() { # SPEC
    "$neatm" show "$1" | awk '/^[^ ].*:$/ { section = substr($1, 1, length($1) - 1); next }
        /^  / { sub(/:.*/, "", $1); print section "." $1; next }
        { sub(/:.*/, "", $1); print $1 }'
}
keys_of "$src/specs/xor.spec" >"$tmp/keys"
keys_of "$src/specs/table1.spec" >>"$tmp/keys"
sort -u "$tmp/keys" -o "$tmp/keys"
"$neatm" help spec >"$tmp/reference"

every_key_explained() {
    local bad=0
    while read -r key; do
        # The key's entry: "  KEY = DEFAULT   (TYPE: LIMITS)", then its help up to the next.
        awk -v key="$key" '$1 == key && $2 == "=" { on = 1; print; next }
            on && !/^      / { exit } on { print }' "$tmp/reference" >"$tmp/entry"
        if ! grep -q . "$tmp/entry"; then
            echo "no entry for $key"; bad=1
        elif ! grep -q 'Source:' "$tmp/entry" || grep -q 'no help given' "$tmp/entry"; then
            echo "$key has no meaning and source:"; cat "$tmp/entry"; bad=1
        fi
    done <"$tmp/keys"
    return $bad
}
check "keys were found in neatm show" test "$(wc -l <"$tmp/keys")" -gt 60
check "every key has its default, limits, meaning and source" every_key_explained
check "a key's entry gives its default and limits" \
    grep -qx '  neat.population = 150   (integer: \[2, 100000\])' "$tmp/reference"
check "open limits are written open" grep -q '^  neatm.range_max = 1   (number: (0, 1\])' \
    "$tmp/reference"
check "docs/spec.md is what neatm help spec --markdown writes (regenerate it if not)" bash -c \
    "'$neatm' help spec --markdown | diff -u '$src/docs/spec.md' -"
check "docs/spec.md has a row for every key" bash -c \
    "while read -r k; do grep -q \"^| \\\`\$k\\\` |\" '$src/docs/spec.md' || { echo \$k; exit 1; }; done <'$tmp/keys'"
check "help spec with an unknown format exits 2" exits_saying 2 "unknown option '--html'" \
    "$neatm" help spec --html

# The man pages, built with neatm: the same as its help, and troff without warnings.
check "neatm-spec.5 is neatm help spec --man" bash -c "'$neatm' help spec --man | cmp - '$man5'"
check "neatm.1 is neatm help --man" bash -c "'$neatm' help --man | cmp - '$man1'"
renders_clean() { # PAGE: groff finds nothing to warn about, and the text names KEY
    groff -man -Tutf8 -ww -z "$1" 2>&1 | { ! grep .; } && man -l "$1" 2>/dev/null | grep -q -- "$2"
}
if command -v groff >/dev/null; then
    check "neatm-spec.5 renders without warnings" renders_clean "$man5" "neat.population"
    check "neatm.1 renders without warnings" renders_clean "$man1" "--only METHOD:RUN"
fi

# The top-level help names every option that a command's own help names.
options_of() { grep -o -- '--[a-z][a-z-]*' | sort -u; }
every_option_listed() {
    "$neatm" --help | options_of >"$tmp/top"
    local bad=0
    for command in run validate show bench inspect replay summarize report; do
        "$neatm" help "$command" | options_of >"$tmp/options"
        local missing
        missing=$(comm -23 "$tmp/options" "$tmp/top")
        [ -z "$missing" ] || { echo "neatm --help lacks $command's" $missing; bad=1; }
    done
    return $bad
}
check "neatm --help lists every option of every command" every_option_listed

# neatm(1) has the sections a man page reader looks for; the spec reference explains the
# language, and its example is a spec that loads (its include found among the specs).
for section in "EXIT STATUS" "ENVIRONMENT" "FILES" "EXAMPLES"; do
    check "neatm(1) has $section" grep -q "^\.SH $section" "$man1"
done
check "neatm-spec(5) has the language" grep -q '^\.SH THE LANGUAGE' "$man5"
check "the reference's example spec validates" bash -c "
    '$neatm' help spec --markdown | sed -n '/^\`\`\`yaml/,/^\`\`\`\$/p' | sed '1d;\$d' >'$tmp/example.spec' &&
    grep -q '^include: table2_env3.spec' '$tmp/example.spec' &&
    cp '$src/specs/table1.spec' '$src/specs/table2_env3.spec' '$tmp/' &&
    '$neatm' validate '$tmp/example.spec'"
finish
