"""What neat-python users expect: a fitness threshold, one progress signature, a population
saved and restored bit for bit, each generation's species and spread, a network drawn."""
import csv
import importlib.util
import os
import warnings

import pytest

import neatm


@pytest.fixture(scope="module")
def xor(root):
    path = os.path.join(root, "python", "examples", "xor_in_python.py")
    spec = importlib.util.spec_from_file_location("xor_in_python", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def xor_spec(root):
    def load(*overrides):
        return neatm.load_spec(os.path.join(root, "specs", "xor.spec"), ["runs=2", *overrides])
    return load


def fitness_only(xor):
    """XOR's fitness as most neat-python fitness functions are: a number, never 'solved'."""
    return lambda net, genome, trial: xor.xor_fitness(net, genome, trial)[0]


# --- A fitness threshold ---------------------------------------------------------------------

def test_a_fitness_threshold_solves_and_stops_a_run(xor, xor_spec):
    spec = xor_spec("generations=60")
    plain = neatm.evolve(spec, fitness_only(xor))
    assert not plain.solved and plain.generations == 60  # a number alone never stops a run
    r = neatm.evolve(spec, fitness_only(xor), fitness_threshold=15.9)
    assert r.solved and r.generations < 60
    assert r.solve_generation == r.generations - 1  # stopped after the solving generation
    assert r.champion.solved and r.champion.fitness >= 15.9
    # The same run as a function that declares a genome solved at that fitness itself.
    declared = neatm.evolve(spec, lambda net, g, t: (lambda f: (f, 0.0, f >= 15.9))(
        fitness_only(xor)(net, g, t)))
    assert (r.generations, r.evaluations, r.solve_generation, r.best_fitness) == \
        (declared.generations, declared.evaluations, declared.solve_generation,
         declared.best_fitness)


def test_the_spec_s_stop_at_fitness_stops_as_neatm_run_does(xor, xor_spec, tmp_path, run_cli,
                                                            root):
    overrides = ("stop_when_solved=false", "stop_at_fitness=15.5", "runs=1")
    spec = xor_spec(*overrides)
    r = neatm.evolve(spec, xor.xor_fitness)
    args = [a for o in overrides for a in ("--set", o)]
    run_cli("run", os.path.join(root, "specs", "xor.spec"), *args, "--quiet", "--out",
            tmp_path / "c")
    rows = list(csv.DictReader(open(tmp_path / "c" / "neat" / "run-00" / "generations.csv")))
    assert r.generations == len(rows) < spec.generations
    assert float(rows[-1]["best_fitness"]) >= 15.5


def test_a_threshold_that_is_not_a_number_is_refused(xor, xor_spec):
    for bad in ("16", float("nan"), True):
        with pytest.raises(ValueError, match="fitness_threshold must be a finite number"):
            neatm.evolve(xor_spec(), fitness_only(xor), fitness_threshold=bad)


# --- One progress signature ------------------------------------------------------------------

def test_run_experiment_and_evolve_give_progress_the_same_info(xor, xor_spec, tmp_path):
    spec = xor_spec("generations=3", "stop_when_solved=false", "runs=1")
    from_c, from_python = [], []
    neatm.run_experiment(spec, tmp_path / "c", progress=from_c.append)
    neatm.evolve(spec, xor.xor_fitness, progress=from_python.append)
    assert all(isinstance(p, neatm.ProgressInfo) for p in from_c + from_python)
    assert from_c[0].population is None
    assert all(isinstance(p.population, neatm.Population) for p in from_python)
    # The C run and the Python run are the same run: the same reports.
    assert len(from_c) == len(from_python) == 3
    for c, py in zip(from_c, from_python):
        assert c._replace(elapsed_seconds=0, population=None) == \
            py._replace(elapsed_seconds=0, population=None)


def test_an_old_evolve_callback_still_works_with_a_warning(xor, xor_spec):
    spec = xor_spec("generations=2", "stop_when_solved=false")
    seen = []
    with pytest.warns(DeprecationWarning, match="take one ProgressInfo"):
        neatm.evolve(spec, xor.xor_fitness, progress=lambda gen, pop: seen.append(
            (gen, pop.species_count)))
    assert [gen for gen, _ in seen] == [0, 1] and all(n > 0 for _, n in seen)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the one-argument form warns of nothing
        neatm.evolve(spec, xor.xor_fitness, progress=lambda info: None)
    with pytest.raises(TypeError, match="progress must take one argument"):
        neatm.evolve(spec, xor.xor_fitness, progress=lambda a, b, c: None)


# --- Saving and restoring a population -------------------------------------------------------

def test_a_checkpointed_run_goes_on_bit_for_bit(xor, xor_spec, tmp_path):
    spec = xor_spec("generations=25", "stop_when_solved=false")
    whole_reports = []
    whole = neatm.evolve(spec, xor.xor_fitness, progress=whole_reports.append)

    def stop_at_10(info):
        if info.generation == 10:
            raise KeyboardInterrupt  # as a Ctrl-C in the callback would

    checkpoint = tmp_path / "run.checkpoint"
    with pytest.raises(KeyboardInterrupt):
        neatm.evolve(spec, xor.xor_fitness, progress=stop_at_10, checkpoint=checkpoint)
    assert checkpoint.exists()
    resumed_reports = []
    resumed = neatm.evolve(spec, xor.xor_fitness, progress=resumed_reports.append,
                           checkpoint=checkpoint, resume=True)
    assert resumed_reports[0].generation == 11  # went on, not from scratch
    assert not checkpoint.exists()  # the run is over
    assert resumed._replace(champion=None) == whole._replace(champion=None)
    whole.champion.save(tmp_path / "whole.genome")
    resumed.champion.save(tmp_path / "resumed.genome")
    assert (tmp_path / "whole.genome").read_bytes() == \
        (tmp_path / "resumed.genome").read_bytes()
    strip = [p._replace(elapsed_seconds=0, population=None) for p in whole_reports[11:]]
    assert [p._replace(elapsed_seconds=0, population=None) for p in resumed_reports] == strip


def test_a_damaged_or_foreign_checkpoint_is_refused(xor, xor_spec, tmp_path):
    spec = xor_spec("generations=5", "stop_when_solved=false")
    checkpoint = tmp_path / "run.checkpoint"

    def stop_at_2(info):
        if info.generation == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        neatm.evolve(spec, xor.xor_fitness, progress=stop_at_2, checkpoint=checkpoint)
    good = checkpoint.read_bytes()
    with pytest.raises(neatm.NeatmError, match="a checkpoint is there already: resume=True"):
        neatm.evolve(spec, xor.xor_fitness, checkpoint=checkpoint)
    assert checkpoint.read_bytes() == good  # not overwritten
    with pytest.raises(neatm.NeatmError, match="belongs to another run"):
        neatm.evolve(spec, xor.xor_fitness, run=1, checkpoint=checkpoint, resume=True)
    other = xor_spec("generations=5", "neat.add_node=0.5")
    with pytest.raises(neatm.NeatmError, match="belongs to another run \\(spec"):
        neatm.evolve(other, xor.xor_fitness, checkpoint=checkpoint, resume=True)
    damaged = bytearray(good)
    damaged[len(damaged) // 2] ^= 4
    checkpoint.write_bytes(bytes(damaged))
    with pytest.raises(neatm.NeatmError, match="checksum mismatch"):
        neatm.evolve(spec, xor.xor_fitness, checkpoint=checkpoint, resume=True)
    checkpoint.write_bytes(b"population 1\n")
    with pytest.raises(neatm.NeatmError, match="not a checkpoint of neatm.evolve"):
        neatm.evolve(spec, xor.xor_fitness, checkpoint=checkpoint, resume=True)


def test_a_saved_population_breeds_as_the_original(xor, xor_spec, tmp_path):
    neat_def = xor_spec().neat_def("neat")
    pop = neatm.Population(neat_def, 11)
    pop.evaluate(xor.xor_fitness)
    with pytest.raises(neatm.NeatmError, match="before evaluate\\(\\) or after reproduce"):
        pop.save(tmp_path / "pop")
    pop.reproduce()
    pop.save(tmp_path / "pop")
    copy = neatm.Population.load(neat_def, tmp_path / "pop")
    assert copy.generation == pop.generation == 1
    for p in (pop, copy):
        for _ in range(3):
            p.evaluate(xor.xor_fitness)
            p.reproduce()
    pop.save(tmp_path / "a")
    copy.save(tmp_path / "b")
    assert (tmp_path / "a").read_bytes() == (tmp_path / "b").read_bytes()
    wrong = xor_spec("neat.population=20").neat_def("neat")
    with pytest.raises(neatm.NeatmError, match="does not fit the spec"):
        neatm.Population.load(wrong, tmp_path / "a")


# --- Species and the spread of fitness -------------------------------------------------------

def species_csv(path):
    """species.csv's rows by generation, as Species."""
    rows = {}
    for r in csv.DictReader(open(path)):
        rows.setdefault(int(r["generation"]), []).append(neatm.Species(
            int(r["role"]), int(r["species"]), int(r["size"]), float(r["min_fitness"]),
            float(r["mean_fitness"]), float(r["max_fitness"])))
    return rows


def test_each_generation_s_species_and_spread_are_reported_and_recorded(xor, xor_spec,
                                                                        tmp_path):
    spec = xor_spec("generations=6", "stop_when_solved=false")
    reports = []
    neatm.run_experiment(spec, tmp_path / "c", progress=reports.append)
    python_reports = []
    neatm.evolve(spec, xor.xor_fitness, progress=python_reports.append)
    population = spec.struct.neat.population
    for run in range(spec.runs):
        folder = tmp_path / "c" / "neat" / ("run-%02d" % run)
        recorded = species_csv(folder / "species.csv")
        rows = list(csv.DictReader(open(folder / "generations.csv")))
        mine = [p for p in reports if p.run == run]
        assert sorted(recorded) == [p.generation for p in mine] == list(range(6))
        for p, row in zip(mine, rows):
            assert list(p.species) == recorded[p.generation]
            assert sum(s.size for s in p.species) == population
            assert len(p.species) == int(row["species"])
            assert p.max_fitness == float(row["best_fitness"])
            assert p.median_fitness == float(row["median_fitness"])
            assert p.min_fitness == min(s.min_fitness for s in p.species)
            assert p.min_fitness <= p.median_fitness <= p.max_fitness
        if run == 0:  # evolve's run 0 is this run: its Population says the same
            assert [list(p.species) for p in python_reports] == \
                [recorded[g] for g in range(6)]


def test_a_population_s_species_are_its_genomes(xor, xor_spec):
    pop = neatm.Population(xor_spec().neat_def("neat"), 3)
    pop.evaluate(xor.xor_fitness)
    species = pop.species()
    assert len(species) == pop.species_count
    assert sum(s.size for s in species) == pop.size
    assert min(s.min_fitness for s in species) == pop.fitnesses.min()
    assert max(s.max_fitness for s in species) == pop.fitnesses.max()
    assert len({s.id for s in species}) == len(species)


# --- Drawing a network -----------------------------------------------------------------------

def test_a_network_is_drawn_with_graphviz(xor, xor_spec, tmp_path, monkeypatch):
    r = neatm.evolve(xor_spec(), xor.xor_fitness)
    g = r.champion
    dot = g.to_dot()
    assert dot.startswith("digraph genome {") and dot.rstrip().endswith("}")
    for node in g.nodes:
        assert "  n%d [label=" % node["id"] in dot
    for c in g.connections:
        assert "  n%d -> n%d [" % (c["src"], c["dst"]) in dot
    assert dot.count(" -> ") == len(g.connections)
    assert "<svg" in open(g.draw(tmp_path / "net.svg")).read()
    assert (tmp_path / "net.png").exists() is False
    g.draw(tmp_path / "net.png")
    assert (tmp_path / "net.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(neatm.NeatmError, match="dot -Tnosuchformat failed"):
        g.draw(tmp_path / "net.nosuchformat")
    monkeypatch.setattr(neatm.core.shutil, "which", lambda name: None)
    with pytest.raises(neatm.NeatmError, match="needs Graphviz's dot"):
        g.draw(tmp_path / "other.svg")
