#!/usr/bin/env bash
# Install what is missing (Debian 12) and build neatm into build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

# graphviz: `dot` draws what `neatm inspect --dot` prints; numpy and pytest: python/'s tests.
packages=(gcc meson ninja-build pkg-config check libyaml-dev python3 python3-venv graphviz
          python3-numpy python3-pytest)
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

# The analysis scripts' Python packages, pinned, in a virtual environment of the repository:
# Debian 12 refuses pip installs into the system Python. `neatm report` and the tests use
# .venv/bin/python3 (NEATM_PYTHON overrides). Installed again when requirements.txt changes
# (the copy in .venv says what it holds); a .venv already there is kept and added to.
if ! cmp -s analysis/requirements.txt .venv/requirements.txt; then
    echo "setup: installing analysis/requirements.txt into .venv"
    [ -x .venv/bin/python3 ] || python3 -m venv .venv
    .venv/bin/python3 -m pip install -q -r analysis/requirements.txt
    cp analysis/requirements.txt .venv/requirements.txt
fi

if [ ! -f build/build.ninja ]; then
    meson setup build --buildtype=release >/dev/null
fi
# The tests' build: warnings are errors (meson's default leaves them warnings for users).
meson configure build -Dwerror=true
ninja -C build >/dev/null
echo "setup: built build/cli/neatm"
