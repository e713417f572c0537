#!/usr/bin/env bash
# The whole test suite: set up what is missing, run the tests on the release build, then again
# under AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")"

# neatm run --mpi is tested under a real mpirun (Debian's Open MPI), before the build is set
# up, so that it finds MPI; the builds then require it (-Dmpi=enabled), so the suite `mpi`
# really runs here and in CI.
if ! command -v mpirun >/dev/null 2>&1 ||
    ! dpkg-query -W -f='${Status}' libopenmpi-dev 2>/dev/null | grep -q "install ok installed"; then
    echo "test: installing openmpi-bin libopenmpi-dev"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq openmpi-bin libopenmpi-dev >/dev/null
fi
scripts/setup.sh
meson configure build -Dmpi=enabled

# The HTML replay is tested in headless Chromium (Debian's package).
if ! command -v chromium >/dev/null 2>&1; then
    echo "test: installing chromium"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium >/dev/null
fi

meson test -C build --print-errorlogs

if [ ! -f build-sanitize/build.ninja ]; then
    meson setup build-sanitize --buildtype=debug -Db_sanitize=address,undefined \
        -Db_lundef=false >/dev/null
fi
meson configure build-sanitize -Dwerror=true -Dmpi=enabled # warnings are errors here, not in users' builds
ninja -C build-sanitize >/dev/null
# The Slurm test (the cluster scripts) and the Python package (a sanitized library does not
# load into an unsanitized python3) run once, on the release build. The timeouts in
# tests/meson.build are for the release build: a debug build under ASan runs 5 to 7 times
# slower (sim_api: 11 s released, 58 s of CPU sanitized), so it gets four times as long.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    meson test -C build-sanitize --print-errorlogs --no-suite slurm --no-suite python \
    --timeout-multiplier 4

scripts/test_install.sh | tee build/install.log

# One closing tally over every Check case and script check of both runs.
cat build/meson-logs/testlog.txt build-sanitize/meson-logs/testlog.txt build/install.log | awk '
    /Checks: [0-9]+, Failures: [0-9]+, Errors: [0-9]+/ {
        gsub(/[,%]/, " "); for (i = 1; i <= NF; i++) {
            if ($i == "Checks:") c = $(i + 1); if ($i == "Failures:") f = $(i + 1);
            if ($i == "Errors:") e = $(i + 1) }
        pass += c - f - e; fail += f + e }
    /^[a-z]*:? ?[0-9]+ passed, [0-9]+ failed$/ {
        for (i = 1; i <= NF; i++) { if ($(i + 1) ~ /^passed/) pass += $i; if ($(i + 1) ~ /^failed/) fail += $i } }
    END { printf "%d passed, %d failed\n", pass, fail }'
# ... and the suites that did not run, by name (meson's SKIP: exit 77), so a skip is never
# silent. CI sets NEATM_NO_SKIP=1, under which a skip fails its suite instead.
.venv/bin/python3 - build/meson-logs/testlog.json build-sanitize/meson-logs/testlog.json <<'EOF2'
import json, sys
for log, build in zip(sys.argv[1:], ["release", "sanitized"]):
    skipped = [t["name"] for t in map(json.loads, open(log)) if t["result"] == "SKIP"]
    if skipped:
        print(f"skipped in the {build} build: {', '.join(skipped)}")
EOF2
