"""Shared fixtures: the source tree (its specs and examples), the neatm command of the same
build, small specs. The package under test is whichever `import neatm` finds: meson's python
suite (tests/test_python.sh) pip-installs it into a scratch folder and puts that first."""
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def neatm_exe():
    exe = os.environ.get("NEATM_EXE", os.path.join(ROOT, "build", "cli", "neatm"))
    if not os.access(exe, os.X_OK):
        pytest.skip("no neatm command at %s (set NEATM_EXE)" % exe)
    return exe


@pytest.fixture
def run_cli(neatm_exe):
    def run(*args):
        return subprocess.run([neatm_exe, *map(str, args)], check=True, capture_output=True,
                              text=True)
    return run


TINY_GATHERING = """include: {root}/specs/table1.spec
runs: 2
generations: 3
epochs: 2
threads: 1
sim:
  steps: 150
  max_step: 0.013   # fast robots: teams gather something in 150 steps, so runs differ
  small_blocks: 6
  medium_blocks: 2
  large_blocks: 0
neat:
  population: 8
"""


@pytest.fixture
def tiny_spec_path(tmp_path):
    path = tmp_path / "tiny.spec"
    path.write_text(TINY_GATHERING.format(root=ROOT))
    return path
