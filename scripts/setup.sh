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

# The project's one Python: a virtual environment of the repository, .venv, made from Debian's
# own interpreter (/usr/bin/python3, the one apt's python3-venv and python3-numpy serve), never
# from whichever python3 comes first on PATH (a pyenv or conda one lacks what apt installs).
# NEATM_PYTHON_BASE names another base interpreter. The analysis packages (pinned) and the
# tests' (pytest) go into it: Debian 12 refuses pip installs into the system Python.
# `neatm report` and every test use .venv/bin/python3 (NEATM_PYTHON overrides). .venv is made
# again when its base or a requirements file changes (the copies in .venv say what it holds).
base=${NEATM_PYTHON_BASE:-/usr/bin/python3}
[ -x "$base" ] || base=$(command -v python3)
base=$(readlink -f "$base")
if [ -d .venv ] && [ "$(cat .venv/neatm-base-python 2>/dev/null)" != "$base" ]; then
    echo "setup: .venv was not made from $base: making it again"
    rm -rf .venv
fi
if ! cmp -s analysis/requirements.txt .venv/requirements.txt ||
    ! cmp -s tests/requirements.txt .venv/tests-requirements.txt; then
    echo "setup: installing analysis/requirements.txt and tests/requirements.txt into .venv ($base)"
    [ -x .venv/bin/python3 ] || "$base" -m venv .venv
    echo "$base" >.venv/neatm-base-python
    .venv/bin/python3 -m pip install -q -r analysis/requirements.txt -r tests/requirements.txt
    cp analysis/requirements.txt .venv/requirements.txt
    cp tests/requirements.txt .venv/tests-requirements.txt
fi

if [ ! -f build/build.ninja ]; then
    meson setup build --buildtype=release >/dev/null
fi
# The tests' build: warnings are errors (meson's default leaves them warnings for users).
meson configure build -Dwerror=true
ninja -C build >/dev/null
echo "setup: built build/cli/neatm"
