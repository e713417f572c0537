"""Loading and validating specs from Python gives what `neatm validate` and `neatm show` say."""
import subprocess

import pytest

import neatm


def test_a_spec_loads_with_its_overrides(root, run_cli):
    spec = neatm.load_spec(root + "/specs/quick.spec", ["runs=2", "neat.population=12"])
    shown = run_cli("show", root + "/specs/quick.spec", "--set", "runs=2",
                    "--set", "neat.population=12").stdout
    assert spec.name == "quick" and spec.task == "gathering"
    assert spec.methods == ["neatm", "neat"]
    assert "methods: [neatm, neat]" in shown
    assert "runs: %d" % spec.runs in shown and spec.runs == 2
    assert "generations: %d" % spec.generations in shown
    assert "  population: 12" in shown and spec.struct.neat.population == 12
    assert "  steps: %d" % spec.gathering.sim.steps in shown
    assert "epochs: %d" % spec.epochs in shown and spec.epochs == spec.gathering.epochs


def test_task_parameters_are_the_tasks_own(root):
    """Gathering's parameters (epochs, sim, neatm) live in the task's struct, reached through
    neatm_gathering_of; a spec of another task has none."""
    assert neatm.TASKS[:2] == ("xor", "gathering")
    xor = neatm.load_spec(root + "/specs/xor.spec")
    assert xor.task == "xor" and xor.gathering is None and xor.epochs is None
    spec = neatm.load_spec(root + "/specs/quick.spec", ["energy.capacity=500", "epochs=3"])
    assert spec.gathering.sim.energy_capacity == 500 and spec.epochs == 3


def test_every_error_is_reported_at_its_place(tmp_path, neatm_exe):
    bad = tmp_path / "bad.spec"
    bad.write_text("task: xor\nruns: -1\nneat:\n  population: many\n  bogus: 3\n")
    errors = neatm.validate_spec(bad)
    cli = subprocess.run([neatm_exe, "validate", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert errors == cli.stderr.strip().splitlines()[:len(errors)]
    assert len(errors) == 3 and all(e.startswith(str(bad) + ":") for e in errors)
    with pytest.raises(neatm.SpecError) as e:
        neatm.load_spec(bad)
    assert e.value.messages == errors


def test_a_valid_spec_has_no_errors_and_a_bad_override_has(root):
    assert neatm.validate_spec(root + "/specs/xor.spec") == []
    errors = neatm.validate_spec(root + "/specs/xor.spec", ["population=5"])
    assert len(errors) == 1 and "neat.population" in errors[0]


def test_a_missing_spec_is_an_error_not_a_crash(tmp_path):
    with pytest.raises(neatm.SpecError) as e:
        neatm.load_spec(tmp_path / "none.spec")
    assert "none.spec" in str(e.value)


def test_run_seeds_are_checked(root):
    spec = neatm.load_spec(root + "/specs/xor.spec")
    with pytest.raises(ValueError):
        spec.run_seed("neatm", 0)  # xor.spec runs NEAT only
    with pytest.raises(ValueError):
        spec.run_seed("neat", spec.runs)
