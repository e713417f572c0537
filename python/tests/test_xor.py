"""A Python fitness through the public callback gives the C XOR task's runs exactly: the same
evaluation counts, generations, champion fitness and champion genome, byte for byte."""
import importlib.util
import json
import os
import signal
import threading

import pytest

import neatm


@pytest.fixture(scope="module")
def xor_example(root):
    path = os.path.join(root, "python", "examples", "xor_in_python.py")
    spec = importlib.util.spec_from_file_location("xor_in_python", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_python_xor_is_the_c_xor(root, tmp_path, run_cli, xor_example):
    runs = 4
    run_cli("run", root + "/specs/xor.spec", "--runs", runs, "--threads", 2, "--quiet",
            "--out", tmp_path / "c")
    records = json.load(open(tmp_path / "c" / "summary.json"))["records"]
    spec = neatm.load_spec(root + "/specs/xor.spec", ["runs=%d" % runs])
    solved = 0
    for rec in records:
        r = neatm.evolve(spec, xor_example.xor_fitness, method="neat", run=rec["run"])
        assert r.seed == rec["seed"]
        assert r.solved == rec["solved"]
        assert r.evaluations == rec["evaluations"]
        assert r.generations == rec["generations"]
        assert r.solve_generation == rec["solve_generation"]
        assert r.best_fitness == rec["best_fitness"]
        assert r.champion.fitness == rec["best_fitness"]
        r.champion.save(tmp_path / "py.genome")
        c_champion = tmp_path / "c" / "neat" / ("run-%02d" % rec["run"]) / "champion.genome"
        assert (tmp_path / "py.genome").read_bytes() == c_champion.read_bytes()
        solved += r.solved
    assert solved >= 2, "too few solved runs to compare first solutions"


def test_a_fitness_that_raises_or_is_not_a_fitness_is_reported(root):
    spec = neatm.load_spec(root + "/specs/xor.spec")
    pop = neatm.Population(spec.neat_def("neat"), 3)

    def broken(net, genome, trial):
        raise ZeroDivisionError("bug in my fitness")
    with pytest.raises(ZeroDivisionError, match="bug in my fitness"):
        pop.evaluate(broken)
    for bad in (float("nan"), -1.0, float("inf")):
        with pytest.raises(ValueError, match="finite and non-negative"):
            pop.evaluate(lambda net, genome, trial: bad)
    with pytest.raises(IndexError):
        pop.genome(pop.size)
    neat_def = spec.neat_def("neat")
    neat_def.population = 0
    with pytest.raises(neatm.NeatmError, match="population"):
        neatm.Population(neat_def, 1)


def test_trials_carry_the_run_s_streams(root):
    """Each call says which genome, trial and generation it is; a fitness may read them."""
    neat_def = neatm.load_spec(root + "/specs/xor.spec").neat_def("neat")
    neat_def.trials = 2  # a NeatDef is a plain struct: Population checks it
    pop = neatm.Population(neat_def, 5)
    calls = []
    pop.evaluate(lambda net, g, t: calls.append(t) or float(t.genome_index + t.trial))
    assert sorted((t.genome_index, t.trial) for t in calls) == \
        [(i, k) for i in range(pop.size) for k in range(2)]
    assert {t.run_seed for t in calls} == {5} and {t.generation for t in calls} == {0}
    assert [pop.genome(i).fitness for i in range(pop.size)] == \
        [i + 0.5 for i in range(pop.size)]
    assert pop.best_index == pop.size - 1


@pytest.mark.parametrize("threads", [1, 2])
def test_a_ctrl_c_during_evaluation_is_raised_after_it_not_lost(root, threads):
    """A Ctrl-C while a Python fitness runs: the generation is evaluated whole (no genome
    left silently at 0, as ctypes would leave the call it interrupts), then it is raised.
    One thread: it comes while the main thread runs the fitness; two: whichever thread runs
    the first call (which thread gets a job is the scheduler's choice, so the test does not
    wait for the main thread to get one)."""
    spec = neatm.load_spec(root + "/specs/xor.spec")
    neat_def = spec.neat_def("neat")
    neat_def.threads = threads
    pop = neatm.Population(neat_def, 3)
    calls, first_call_on_main = [], []
    lock = threading.Lock()

    def fitness(net, genome, trial):
        with lock:
            calls.append(trial.genome_index)
            first = len(calls) == 1
        if first:
            first_call_on_main.append(threading.current_thread() is threading.main_thread())
            signal.raise_signal(signal.SIGINT)
        return 1.0

    with pytest.raises(KeyboardInterrupt):
        pop.evaluate(fitness)
    assert sorted(calls) == list(range(pop.size))
    if threads == 1:
        assert first_call_on_main == [True]  # the signal came while the main thread ran it
    assert [pop.genome(i).fitness for i in range(pop.size)] == [1.0] * pop.size


def test_what_is_lent_for_a_moment_is_refused_after_it(root):
    """A genome of a generation that bred, or the network an evaluation was lent, would be
    freed memory: refused with a reason instead; copies and the champion stay."""
    spec = neatm.load_spec(root + "/specs/xor.spec")
    pop = neatm.Population(spec.neat_def("neat"), 3)
    kept = []
    pop.evaluate(lambda net, g, t: kept.append(net) or 1.0)
    with pytest.raises(neatm.NeatmError, match="lent to one evaluation"):
        kept[0].activate([0.0, 1.0])
    first, copy, champion = pop.genome(0), pop.genome(0).copy(), pop.champion
    assert first.fitness == 1.0
    pop.reproduce()
    with pytest.raises(neatm.NeatmError, match="copy\\(\\) a genome to keep it"):
        first.fitness
    assert copy.fitness == 1.0 and champion.fitness == 1.0
    net = copy.network(spec.struct.neat.slope)
    with pytest.raises(ValueError, match="takes 2 inputs, got 3"):
        net.activate([0.0, 1.0, 1.0])
