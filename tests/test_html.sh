#!/usr/bin/env bash
# `neatm replay --html` in headless Chromium: the page loads without console errors, draws
# (a screenshot is not blank) and plays (a later screenshot differs).
set -u
neatm=$1
src=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ] || ! python3 -c "import matplotlib" 2>/dev/null; then
    echo "chromium or matplotlib missing (test.sh installs them)"
    exit 77 # meson: skipped
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM
. "$(dirname "$0")/lib.sh"
cat >"$tmp/tiny.spec" <<EOF2
include: $src/specs/table2_env3.spec
runs: 1
generations: 2
epochs: 2
sim:
  steps: 600
neat:
  population: 6
EOF2
check "a real run" "$neatm" run "$tmp/tiny.spec" --out "$tmp/r" --quiet
check "replay --html writes the page" "$neatm" replay "$tmp/r/neat/run-00/champion.genome" \
    --spec "$tmp/tiny.spec" --html "$tmp/team.html"
check "the page is self-contained (no fetches, no external scripts)" bash -c \
    "! grep -qiE 'src=\"http|href=\"http|fetch\\(|XMLHttpRequest' '$tmp/team.html'"

# As the workplace's probe runs it: no sandbox as root, no background networking.
run_browser() {
    timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$tmp/profile-$1" --enable-logging=stderr --v=0 --window-size=760,860 \
        "${@:2}" "file://$tmp/team.html"
}
check "early screenshot" run_browser a --virtual-time-budget=100 --screenshot="$tmp/early.png"
cp "$tmp/err" "$tmp/early.log"
check "later screenshot" run_browser b --virtual-time-budget=6000 --screenshot="$tmp/late.png"
cp "$tmp/err" "$tmp/late.log"
check "no console errors" bash -c "! grep -hiE 'CONSOLE.*(error|uncaught)|Uncaught' '$tmp/early.log' '$tmp/late.log'"
check "the page ran and drew frames, without script errors" bash -c \
    "run_dom() { timeout 120 '$browser' --headless --no-sandbox --disable-gpu --disable-quic \
       --no-first-run --disable-background-networking --disable-component-update --disable-sync \
       --user-data-dir='$tmp/profile-c' --virtual-time-budget=3000 --dump-dom 'file://$tmp/team.html'; };
     run_dom 2>/dev/null >'$tmp/dom.html';
     grep -q '<title>neatm replay</title>' '$tmp/dom.html' &&
     grep -oE 'data-frames-drawn=\"[0-9]+\"' '$tmp/dom.html' | grep -qvE '\"(0|1)\"'"
check "screenshots are not blank and change as it plays" python3 -c "
import matplotlib.image as im
import numpy as np
a = im.imread('$tmp/early.png')[..., :3]
b = im.imread('$tmp/late.png')[..., :3]
assert a.shape == b.shape, (a.shape, b.shape)
assert a.std() > 0.02 and b.std() > 0.02, (a.std(), b.std())   # something is drawn
changed = np.abs(a - b).sum(axis=2) > 0.05
assert changed.mean() > 0.0005, changed.mean()                  # and it moved
"
finish
