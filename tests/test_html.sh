#!/usr/bin/env bash
# `neatm replay --html` in headless Chromium: the page loads without console errors, draws
# (a screenshot is not blank) and plays (a later screenshot differs); its title names the run,
# generation, lifetime and seed; its legend's swatches are drawn in the colours the world is
# drawn in; robots are big enough to see; cones (off by default) and trails show when asked.
set -u
neatm=$1
src=$2
. "$(dirname "$0")/lib.sh"
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || skip "no chromium (test.sh installs it)"
use_project_python "$src" matplotlib
tmp=$(mktemp -d "${TMPDIR:-/tmp}/neatm-test-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT # a signal's exit runs the EXIT trap too (meson stops a test with TERM)
trap 'exit 143' TERM
cat >"$tmp/tiny.spec" <<EOF2
include: $src/specs/table2_env3.spec
runs: 1
generations: 2
epochs: 2
sim:
  steps: 600
neat:
  population: 6
fixed_body:
  ir_range: 0.05   # cones long enough for the screenshots to count their pixels
EOF2
check "a real run" "$neatm" run "$tmp/tiny.spec" --out "$tmp/r" --quiet
check "replay --html writes the page" bash -c "'$neatm' replay '$tmp/r/neat/run-00/champion.genome' \
    --spec '$tmp/tiny.spec' --html '$tmp/team.html' >'$tmp/replay.txt'"
check "the page names the types from their tables" bash -c \
    "grep -q '\"sensor_types\":\[{\"name\":\"ir\",\"label\":\"IR\"' '$tmp/team.html' &&
     grep -q '\"block_types\":\[{\"name\":\"small\"' '$tmp/team.html' &&
     grep -qE '\"type\":\"(ir|ultrasonic)\"' '$tmp/team.html'"
check "the page is self-contained (no fetches, no external scripts)" bash -c \
    "! grep -qiE 'src=\"http|href=\"http|fetch\\(|XMLHttpRequest' '$tmp/team.html'"
seed=$(sed -n 's/^seed //p' "$tmp/r/neat/run-00/run.txt")
generation=$(sed -n 's/^best_generation //p' "$tmp/r/neat/run-00/run.txt")
cp "$tmp/r/neat/run-00/champion.genome" "$tmp/loose.genome"
check "a genome outside a results folder is named by its path" bash -c "'$neatm' replay \
    '$tmp/loose.genome' --spec '$tmp/tiny.spec' --seed $seed --generation $generation \
    --html '$tmp/loose.html' >/dev/null && grep -qF '{\"source\":\"$tmp/loose.genome\",' '$tmp/loose.html'"
mkdir -p "$tmp/odd\"</script>name"
cp "$tmp/loose.genome" "$tmp/odd\"</script>name/g.genome"
check "a path that would end the page's script is escaped" bash -c "'$neatm' replay \
    '$tmp/odd\"</script>name/g.genome' --spec '$tmp/tiny.spec' --seed $seed --generation $generation \
    --html '$tmp/odd.html' >/dev/null && [ \$(grep -c '</script>' '$tmp/odd.html') -eq 1 ] &&
    grep -qF 'odd\\\"\\u003c/script\\u003ename/g.genome' '$tmp/odd.html'"

# As the workplace's probe runs it: no sandbox as root, no background networking. The page
# reads its view from the address's fragment (#paused&cones&trails&lifetime=K&step=S), so a
# screenshot shows a chosen frame, not one that depends on how fast the page ran. The page is
# $tmp/team.html unless $page names another.
run_browser() {
    local name=$1 view=$2
    shift 2
    timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$tmp/profile-$name" --enable-logging=stderr --v=0 --window-size=1100,900 \
        --hide-scrollbars "$@" "file://$tmp/${page:-team.html}$view"
}
# Up to three tries: on a loaded machine headless Chromium now and then exits without writing
# the picture (seen in CI beside a long experiment: the early shot missing, the later one
# there). What is checked is the page, not Chromium's start-up.
shoot() {
    local try
    for try in 1 2 3; do
        rm -rf "$tmp/profile-$1"
        run_browser "$1" "$2" --virtual-time-budget="$3" --screenshot="$tmp/$1.png" &&
            cp "$tmp/err" "$tmp/$1.log" && [ -s "$tmp/$1.png" ] && return 0
    done
    return 1
}
dom() { run_browser "$1" "$2" --virtual-time-budget=2000 --dump-dom >"$tmp/$1.html" 2>"$tmp/$1.log"; }

check "early screenshot" shoot early "" 100
check "later screenshot" shoot late "" 6000
check "a still frame" shoot still "#paused" 1000
check "its DOM" dom still "#paused"
check "the same frame with cones" shoot cones "#paused&cones" 1000
check "a later frame without trails" shoot notrails "#paused&step=400" 1000
check "the same frame with trails" shoot trails "#paused&step=400&trails" 1000
check "lifetime 2's DOM" dom second "#paused&lifetime=2"
check "the playing page's DOM" dom playing ""
# A heterogeneous team's page: each robot drawn with its role's body, the legend per role.
cat >"$tmp/roles.spec" <<EOF2
include: $tmp/tiny.spec
methods: [neatm]
team:
  roles: 2
EOF2
check "a real team run" "$neatm" run "$tmp/roles.spec" --out "$tmp/roles" --quiet
check "replay --html of a team" bash -c \
    "'$neatm' replay '$tmp/roles/neatm/run-00/champion.genome' --html '$tmp/roles.html' >/dev/null"
page=roles.html check "the team page with cones" shoot rolescones "#paused&cones" 1000
page=roles.html check "the team page's DOM" dom rolesdom "#paused&cones"
check "the team page's legend names each role's sensors" bash -c \
    "grep -q 'robot r plays role r mod 2' '$tmp/rolesdom.html' && grep -q 'role 1: ' '$tmp/rolesdom.html'"
check "no console errors" bash -c "! grep -hiE 'CONSOLE.*(error|uncaught)|Uncaught' '$tmp'/*.log"
check "the page ran and drew frames, without script errors" bash -c \
    "grep -q '<title>neatm replay: NEAT' '$tmp/playing.html' &&
     grep -oE 'data-frames-drawn=\"[0-9]+\"' '$tmp/playing.html' | grep -qvE '\"(0|1)\"'"
check "the title names method, run, generation, lifetime and seed" grep -q \
    "<h1 id=\"title\"[^>]*>NEAT, run 0, generation $generation, lifetime 1 of 2, seed $seed</h1>" \
    "$tmp/still.html"
check "another lifetime can be chosen, and the title says which" grep -q \
    "<h1 id=\"title\"[^>]*>NEAT, run 0, generation $generation, lifetime 2 of 2, seed $seed</h1>" \
    "$tmp/second.html"
check "the choice lists each lifetime as the replay measured it" python3 -c "
import re
replay = re.findall(r'lifetime (\d+): ([0-9.e+-]+)% gathered', open('$tmp/replay.txt').read())
page = re.findall(r'<option value=\"(\d+)\"[^>]*>lifetime (\d+): ([0-9.e+-]+)% gathered', open('$tmp/still.html').read())
assert len(replay) == 2 and [(k, v) for _, k, v in page] == replay, (replay, page)
"
"$neatm" replay "$tmp/r/neat/run-00/champion.genome" --spec "$tmp/tiny.spec" --set epochs=1 \
    --html "$tmp/one-lifetime.html" >/dev/null 2>&1 # exit 4: one epoch is not the run's fitness
page=one-lifetime.html check "one lifetime's DOM" dom one "#paused"
check "one lifetime offers no choice of lifetime" bash -c \
    "grep -q '<select id=\"lifetime\" hidden=\"\">' '$tmp/one.html' &&
     ! grep -q '<select id=\"lifetime\" hidden=\"\">' '$tmp/still.html' &&
     grep -q 'lifetime 1 of 1, seed' '$tmp/one.html'"
check "cones and trails are off by default" python3 -c "
import re
dom = open('$tmp/playing.html').read()
for box in ('cones', 'trails'):
    tag = re.search(r'<input[^>]*id=\"%s\"[^>]*>' % box, dom).group(0)
    assert 'checked' not in tag, tag
"
check "each block not yet gathered is labelled attached/needed" python3 -c "
import re
dom = open('$tmp/still.html').read()
labels = re.search(r'data-block-labels=\"([^\"]*)\"', dom).group(1).split()
assert len(labels) == 15, labels                              # 10 small, 5 medium, none in yet
assert labels.count('0/1') == 10 and labels.count('0/2') == 5, labels
"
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
# The page records where it drew its title, legend swatches and canvas (data-rect, CSS pixels
# = screenshot pixels at scale 1); the screenshot must show them there, in those colours.
cat >"$tmp/look.py" <<'EOF2'
import re, sys
import matplotlib.image as im
import numpy as np

dom = open(sys.argv[1]).read()
shot = im.imread(sys.argv[2])[..., :3]

def rect(tag):
    x, y, w, h = (int(round(float(v))) for v in re.search(r'data-rect="([^"]*)"', tag).group(1).split(','))
    return shot[y:y + h, x:x + w]

def rgb(hex_color):
    return np.array([int(hex_color[i:i + 2], 16) / 255 for i in (1, 3, 5)])

def near(region, color, tol=0.03):
    return (np.abs(region - rgb(color)).max(axis=2) < tol).sum()

title = re.search(r'<h1 id="title"[^>]*>', dom).group(0)
ink = (rect(title).mean(axis=2) < 0.4).mean()
assert ink > 0.02, 'title not drawn: %.4f of its box is ink' % ink
swatches = re.findall(r'<span class="swatch"[^>]*>', dom)
keys = [re.search(r'data-key="([^"]*)"', s).group(1) for s in swatches]
for want in ('zone', 'block0', 'block1', 'gathered', 'robot', 'holding', 'ir', 'ultrasonic', 'trail'):
    assert want in keys, (want, keys)
for s, key in zip(swatches, keys):
    color = re.search(r'data-color="(#[0-9a-f]{6})"', s).group(1)
    region = rect(s)
    assert region.size and near(region, color) > 0.8 * region.shape[0] * region.shape[1], \
        'swatch %s not drawn in %s' % (key, color)
canvas = rect(re.search(r'<canvas id="world"[^>]*>', dom).group(0))
for key in ('zone', 'block0', 'block1', 'robot'):
    color = re.search(r'data-key="%s" data-color="(#[0-9a-f]{6})"' % key, dom).group(1)
    assert near(canvas, color) > 20, 'the world shows no %s in its legend colour %s' % (key, color)
# 20 robots at their true 0.004 (under 3 px) would make ~130 pixels of robot colour.
robot = re.search(r'data-key="robot" data-color="(#[0-9a-f]{6})"', dom).group(1)
assert near(canvas, robot, 0.1) > 20 * 30, 'robots too small: %d px' % near(canvas, robot, 0.1)
EOF2
check "title and legend are drawn, in the world's colours" python3 "$tmp/look.py" \
    "$tmp/still.html" "$tmp/still.png"
check "IR cones show when cones are on" python3 -c "
import matplotlib.image as im
import numpy as np
off = im.imread('$tmp/still.png')[..., :3]
on = im.imread('$tmp/cones.png')[..., :3]
changed = np.abs(on - off).max(axis=2) > 0.05
r, g, b = on[..., 0], on[..., 1], on[..., 2]
ir = changed & (r > g + 0.1) & (np.abs(g - b) < 0.06)             # pale red over the floor
assert ir.sum() > 2000, ir.sum()                                  # 60 cones
"
# Cones of range 1 (as evolved bodies often have) over the whole arena: every robot's are
# outlined and the zone still shows; a chosen robot's are filled, under the blocks.
cat >"$tmp/wide.spec" <<EOF2
include: $tmp/tiny.spec
methods: [neat]
fixed_body:
  ir_range: 1.0
  ir_fov: 1.5
  ultrasonic_range: 1.0
EOF2
check "a run with cones of range 1" "$neatm" run "$tmp/wide.spec" --out "$tmp/w" --quiet
check "its replay page" bash -c \
    "'$neatm' replay '$tmp/w/neat/run-00/champion.genome' --html '$tmp/wide.html' >/dev/null"
page=wide.html check "a wide body's frame" shoot widestill "#paused" 1000
page=wide.html check "a wide body's frame, cones on" shoot widecones "#paused&cones" 1000
page=wide.html check "a wide body's frame, robot 3's cones" shoot wideone "#paused&cones&robot=3" 1000
page=wide.html check "its DOM" dom wideonedom "#paused&cones&robot=3"
# An address naming no robot (negative, fractional, empty, past the last, not a number)
# leaves every robot's cones outlined, never robot 0's filled.
outlined_for() { dom wide_bad "#paused&cones&robot=$1" && grep -q 'data-cones="outlined"' "$tmp/wide_bad.html"; }
for bad in -1 1.5 "" 20 x; do
    page=wide.html check "#cones&robot=$bad names no robot: every robot's cones outlined" outlined_for "$bad"
done
small=$(grep -o '"block_types":\[{"name":"small","colour":"#[0-9a-f]*"' "$tmp/wide.html" | grep -o '#[0-9a-f]*')
check "cones of range 1 leave the zone and the blocks in sight" python3 -c "
import re
import matplotlib.image as im
import numpy as np
off = im.imread('$tmp/widestill.png')[..., :3]
every = im.imread('$tmp/widecones.png')[..., :3]
one = im.imread('$tmp/wideone.png')[..., :3]
def near(img, hex_color, tol=0.03):
    c = np.array([int(hex_color[i:i + 2], 16) / 255 for i in (1, 3, 5)])
    return (np.abs(img - c).max(axis=2) < tol).sum()
changed = lambda img: (np.abs(img - off).max(axis=2) > 0.05).sum()
assert changed(every) > 5000 and changed(one) > 5000, (changed(every), changed(one))
zone, small = '#cfe8cf', '$small'
assert near(off, small) > 100, near(off, small)
assert near(every, zone) > 0.6 * near(off, zone), ('zone', near(every, zone), near(off, zone))
for name, img in (('every robot', every), ('robot 3', one)):
    assert near(img, small) > 0.9 * near(off, small), (name, near(img, small), near(off, small))
dom = open('$tmp/wideonedom.html').read()
assert 'data-cones=\"robot 3 filled\"' in dom, re.findall(r'data-cones=\"[^\"]*\"', dom)
"
check "trails show when trails are on" python3 -c "
import re
import matplotlib.image as im
import numpy as np
color = re.search(r'data-key=\"trail\" data-color=\"#(\w{6})\"', open('$tmp/still.html').read()).group(1)
off = im.imread('$tmp/notrails.png')[..., :3]
on = im.imread('$tmp/trails.png')[..., :3]
changed = np.abs(on - off).max(axis=2) > 0.05
trail = np.abs(on - np.array([int(color[i:i + 2], 16) for i in (0, 2, 4)]) / 255).max(axis=2) < 0.1
assert (changed & trail).sum() > 500, (changed & trail).sum()
"
finish
