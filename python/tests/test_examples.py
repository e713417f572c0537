"""The example scripts run, shortened, and write what they say."""
import os
import subprocess
import sys

import pytest


def test_evolve_and_replay_writes_its_page_and_figure(root, tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(root, "python", "examples", "evolve_and_replay.py")
    out = subprocess.run([sys.executable, script, "--out", str(tmp_path), "--generations", "2",
                          "--set", "neat.population=6", "--set", "epochs=2",
                          "--set", "sim.steps=200", "--set", "sim.max_step=0.013"],
                         capture_output=True, text=True, timeout=900)  # a watchdog
    assert out.returncode == 0, out.stderr
    assert "as the run recorded" in out.stdout
    assert (tmp_path / "team.html").stat().st_size > 1000
    assert (tmp_path / "evolve_and_replay.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "results" / "neatm" / "run-00" / "run.txt").exists()


def test_xor_in_python_solves_and_says_so(root):
    script = os.path.join(root, "python", "examples", "xor_in_python.py")
    out = subprocess.run([sys.executable, script, "--runs", "1"], capture_output=True,
                         text=True, timeout=900)  # a watchdog
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("run 0: solved in generation ")
