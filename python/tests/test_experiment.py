"""run_experiment from Python writes the folder `neatm run` writes, reports every generation,
stops when the progress callback raises, and resumes bit for bit."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

import neatm


def same_results(root, a, b):
    """tests/same_results.py: the same files, the same contents timing aside."""
    r = subprocess.run([sys.executable, os.path.join(root, "tests", "same_results.py"),
                        str(a), str(b)], capture_output=True, text=True)
    return r.returncode == 0, r.stderr


def test_a_run_from_python_equals_the_command_s(root, tiny_spec_path, tmp_path, run_cli):
    spec = neatm.load_spec(tiny_spec_path)
    seen = []
    neatm.run_experiment(spec, tmp_path / "py", progress=seen.append)
    run_cli("run", tiny_spec_path, "--quiet", "--out", tmp_path / "cli")
    same, why = same_results(root, tmp_path / "py", tmp_path / "cli")
    assert same, why
    # One report per generation of every run, in order, the last of each run saying so.
    want = [(m, r, g) for m in spec.methods for r in range(spec.runs)
            for g in range(spec.generations)]
    assert [(p.method, p.run, p.generation) for p in seen] == want
    assert [p.run_finished for p in seen] == [g == spec.generations - 1 for _, _, g in want]
    assert [p.job for p in seen] == [i // spec.generations for i in range(len(want))]
    records = json.load(open(tmp_path / "py" / "summary.json"))["records"]
    finished = [p for p in seen if p.run_finished]
    assert [p.best_fitness for p in finished] == [r["best_fitness"] for r in records]


def test_an_exception_in_progress_stops_the_run_and_resume_goes_on(root, tiny_spec_path,
                                                                    tmp_path, run_cli):
    spec = neatm.load_spec(tiny_spec_path)

    def stop_at_second_generation(p):
        if p.generation == 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        neatm.run_experiment(spec, tmp_path / "py", progress=stop_at_second_generation)
    assert (tmp_path / "py" / "neatm" / "run-00" / "checkpoint").exists()
    assert not (tmp_path / "py" / "neatm" / "run-00" / "run.txt").exists()
    neatm.run_experiment(spec, tmp_path / "py", resume=True)
    run_cli("run", tiny_spec_path, "--quiet", "--out", tmp_path / "cli")
    same, why = same_results(root, tmp_path / "py", tmp_path / "cli")
    assert same, why


def test_only_runs_then_summarize_equal_the_whole_run(root, tiny_spec_path, tmp_path, run_cli):
    spec = neatm.load_spec(tiny_spec_path)
    for method in spec.methods:
        for run in range(spec.runs):
            neatm.run_experiment(spec, tmp_path / "py", only=(method, run))
    assert not (tmp_path / "py" / "summary.json").exists()
    neatm.summarize(spec, tmp_path / "py")
    run_cli("run", tiny_spec_path, "--quiet", "--out", tmp_path / "cli")
    same, why = same_results(root, tmp_path / "py", tmp_path / "cli")
    assert same, why
    with pytest.raises(ValueError):
        neatm.run_experiment(spec, tmp_path / "x", only=("neatm", spec.runs))


def test_a_refused_run_raises_with_the_reason(tiny_spec_path, tmp_path):
    spec = neatm.load_spec(tiny_spec_path)
    neatm.run_experiment(spec, tmp_path / "a")
    other = neatm.load_spec(tiny_spec_path, ["seed=2"])
    with pytest.raises(neatm.RunError) as e:
        neatm.run_experiment(other, tmp_path / "a", resume=True)
    assert e.value.status == 2 and "spec changed" in str(e.value)
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(neatm.RunError) as e:
        neatm.run_experiment(spec, tmp_path / "file" / "out")
    assert e.value.status == 1 and "file" in str(e.value)


def test_ctrl_c_stops_a_run_without_progress_and_leaves_its_checkpoint(root, tmp_path,
                                                                       tiny_spec_path):
    """SIGINT while the C run goes on: KeyboardInterrupt after the current generation."""
    out = tmp_path / "out"
    script = ("import sys; sys.path.insert(0, %r); import neatm\n"
              "spec = neatm.load_spec(%r, ['generations=100000', 'runs=1'])\n"
              "try:\n"
              "    neatm.run_experiment(spec, %r)\n"
              "except KeyboardInterrupt:\n"
              "    sys.exit(42)\n" % (os.path.join(root, "python"), str(tiny_spec_path), str(out)))
    child = subprocess.Popen([sys.executable, "-c", script])
    checkpoint = out / "neatm" / "run-00" / "checkpoint"
    try:
        for _ in range(6000):  # a watchdog of ten minutes, not a timing
            if checkpoint.exists() or child.poll() is not None:
                break
            time.sleep(0.1)
        assert checkpoint.exists(), "the run never checkpointed"
        child.send_signal(signal.SIGINT)
        assert child.wait(timeout=600) == 42
    finally:
        child.kill()
    assert checkpoint.exists() and not (out / "neatm" / "run-00" / "run.txt").exists()
