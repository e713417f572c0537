#!/usr/bin/env bash
# Install what is missing (Debian 12) and build neatm into build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(gcc meson ninja-build pkg-config check libyaml-dev python3)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The analysis scripts' Python packages, pinned.
if ! python3 -c "import numpy, scipy, matplotlib" 2>/dev/null; then
    echo "setup: installing analysis/requirements.txt"
    python3 -m pip install -q -r analysis/requirements.txt 2>&1 | grep -v "^WARNING: Running pip as" || true
fi

if [ ! -f build/build.ninja ]; then
    meson setup build --buildtype=release >/dev/null
fi
# The tests' build: warnings are errors (meson's default leaves them warnings for users).
meson configure build -Dwerror=true
ninja -C build >/dev/null
echo "setup: built build/cli/neatm"
