"""Genomes from a results folder, and worlds built from a spec and a genome: stepped from
Python they live the lifetime the run evaluated and `neatm replay` re-evaluates."""
import json
import signal

import numpy as np
import pytest

import neatm


@pytest.fixture(scope="module")
def results(tmp_path_factory, tiny_spec_text):
    d = tmp_path_factory.mktemp("results")
    (d / "tiny.spec").write_text(tiny_spec_text)
    spec = neatm.load_spec(d / "tiny.spec")
    neatm.run_experiment(spec, d / "out")
    return spec, d / "out"


@pytest.fixture(scope="module")
def tiny_spec_text(root):
    from conftest import TINY_GATHERING
    return TINY_GATHERING.format(root=root)


def champion_of(out, method, run):
    folder = out / method / ("run-%02d" % run)
    return neatm.load_genome(folder / "champion.genome"), neatm.run_origin(folder / "run.txt")


def test_a_genomes_accessors_read_every_gene_its_file_holds(results):
    """Nodes, connections and body through the library's accessors, against the file's own
    lines (format 1: nodes, conns, then the body's sensors line and one line a sensor)."""
    _, out = results
    for method in ("neat", "neatm"):
        path = out / method / "run-00" / "champion.genome"
        g = neatm.load_genome(path)
        lines = path.read_text().split("\n")
        at = lines.index(next(x for x in lines if x.startswith("nodes ")))
        n = int(lines[at].split()[1])
        kinds = {v: k for k, v in neatm.core.NODE_KINDS.items()}
        assert [(int(i), kinds[k]) for i, k in (x.split() for x in lines[at + 1:at + 1 + n])] \
            == [(int(i), int(k)) for i, k in g.nodes]
        at += 1 + n
        n = int(lines[at].split()[1])
        conns = [x.split() for x in lines[at + 1:at + 1 + n]]
        assert [(int(i), int(s), int(d), float.fromhex(w), bool(int(e)))
                for i, s, d, w, e, _frozen in conns] == \
            [(int(i), int(s), int(d), float(w), bool(e)) for i, s, d, w, e in g.connections]
        at += 1 + n
        body = lines[at].split()
        assert body[0] == "sensors" and int(body[1]) == len(g.sensors) > 0
        fov, rng = [float.fromhex(v) for v in body[2:4]], [float.fromhex(v) for v in body[4:6]]
        types = {v: k for k, v in neatm.core.SENSOR_TYPES.items()}
        for line, s in zip(lines[at + 1:], g.sensors):
            _, kind, bearing, orientation, _ = line.split()
            assert (kind, float.fromhex(bearing), float.fromhex(orientation)) == \
                (s["type"], s["bearing"], s["orientation"])
            assert (fov[types[kind]], rng[types[kind]]) == (s["fov"], s["range"])


def test_a_genome_reads_as_the_summary_describes_it(results, tmp_path):
    spec, out = results
    records = json.load(open(out / "summary.json"))["records"]
    for rec in records:
        g, (seed, best_generation) = champion_of(out, rec["method"], rec["run"])
        assert seed == rec["seed"] == spec.run_seed(rec["method"], rec["run"])
        assert best_generation == rec["best_generation"]
        assert g.fitness == rec["best_fitness"]
        assert g.hidden_nodes == rec["champion"]["hidden_nodes"]
        assert int(g.connections["enabled"].sum()) == rec["champion"]["connections"]
        assert [s["type"] for s in g.sensors] == [s["type"] for s in rec["champion"]["sensors"]]
        assert np.allclose([s["range"] for s in g.sensors],
                           [s["range"] for s in rec["champion"]["sensors"]], rtol=1e-5)
        assert list(g.nodes["kind"]).count(1) == len(g.sensors) + 1  # the ground sensor too
        g.check()
        g.save(tmp_path / "again.genome")
        folder = out / rec["method"] / ("run-%02d" % rec["run"])
        assert (tmp_path / "again.genome").read_bytes() == \
            (folder / "champion.genome").read_bytes()


def test_a_broken_genome_is_refused_naming_the_line(tmp_path):
    (tmp_path / "broken.genome").write_text("neatm-genome 1\nfitness 0x0p+0\n")
    with pytest.raises(neatm.NeatmError, match="broken.genome:3: "):
        neatm.load_genome(tmp_path / "broken.genome")
    with pytest.raises(neatm.NeatmError, match="none.genome"):
        neatm.load_genome(tmp_path / "none.genome")


def test_a_world_lives_the_lifetimes_replay_re_evaluates(results):
    spec, out = results
    gathered = 0
    for method in spec.methods:
        for run in range(spec.runs):
            g, (seed, generation) = champion_of(out, method, run)
            want = neatm.replay(spec, g, seed, generation)
            assert want["fitness"] == g.fitness  # the recorded fitness, as `neatm replay` checks
            for epoch in range(spec.epochs):
                w = neatm.World(spec, g, run_seed=seed, generation=generation, epoch=epoch)
                w.run()
                assert w.fitness == want["epoch"][epoch]
                gathered += w.fitness["value_gathered"] > 0
    assert gathered, "no team gathered anything: the comparison says little"


def test_a_recurrent_world_gives_each_robot_its_own_state(tmp_path, tiny_spec_text):
    """Evaluation gives each robot of a recurrent network its own state (docs/model.md 10):
    a World must too, or its lifetime is not the run's."""
    (tmp_path / "rec.spec").write_text(tiny_spec_text + """  recurrent: true
  add_node: 0.9
  add_link: 0.9
""")
    spec = neatm.load_spec(tmp_path / "rec.spec")
    neatm.run_experiment(spec, tmp_path / "out")
    checked = 0
    for method in spec.methods:
        for run in range(spec.runs):
            g, (seed, generation) = champion_of(tmp_path / "out", method, run)
            if g.hidden_nodes == 0:
                continue  # no state to keep apart: it cannot tell
            want = neatm.replay(spec, g, seed, generation)
            assert want["fitness"] == g.fitness
            for epoch in range(spec.epochs):
                w = neatm.World(spec, g, run_seed=seed, generation=generation, epoch=epoch)
                w.run()
                assert w.fitness == want["epoch"][epoch], (method, run, epoch)
                checked += 1
    assert checked, "no champion with a hidden node: the test says nothing"


def test_robots_blocks_and_sensors_read_the_world(results):
    spec, out = results
    g, _ = champion_of(out, "neatm", 0)
    w = neatm.World(spec, g, seed=5)
    sim = spec.gathering.sim
    robots, blocks = w.robots, w.blocks
    assert len(robots) == sim.robots and len(blocks) == sum(sim.blocks)
    assert ((robots["x"] > 0) & (robots["x"] < sim.width)).all()
    assert (robots["block"] == -1).all() and not blocks["gathered"].any()
    assert list(blocks["type"]).count(0) == sim.blocks[0]
    readings = w.sensors()
    assert readings.shape == (sim.robots, len(g.sensors) + 1)
    assert np.array_equal(readings[3], w.sensors(3))
    assert ((readings >= 0) & (readings <= 1)).all()
    before = w.hash
    w.step(10)
    assert w.steps == 10 and w.hash != before
    assert not np.array_equal(w.robots[["x", "y"]], robots[["x", "y"]])
    with pytest.raises(IndexError):
        w.sensors(sim.robots)


def test_a_python_controller_drives_the_robots(results):
    """The genome's network driven from Python, ground sensor first as evaluation feeds it,
    moves every robot as the C controller does; a constant one moves them otherwise."""
    spec, out = results
    g, _ = champion_of(out, "neatm", 1)
    net = g.network(spec.struct.neat.slope)
    by_c, by_python = neatm.World(spec, g, seed=9), neatm.World(spec, g, seed=9)
    by_c.step(40)
    by_python.step(40, controller=lambda robot, s: net.activate([s[-1], *s[:-1]]))
    assert by_python.hash == by_c.hash
    straight = neatm.World(spec, g, seed=9).step(40, controller=lambda robot, s: (0.9, 0.9))
    assert straight.hash != by_c.hash

    def broken(robot, s):
        raise RuntimeError("controller bug")
    with pytest.raises(RuntimeError, match="controller bug"):
        neatm.World(spec, g, seed=9).step(5, controller=broken)


def test_the_html_replay_is_written_whole(results, tmp_path):
    spec, out = results
    g, (seed, generation) = champion_of(out, "neat", 0)
    neatm.save_replay_html(spec, g, tmp_path / "team.html", seed, generation,
                           source="NEAT, run 0")
    page = (tmp_path / "team.html").read_text()
    assert page.lstrip().lower().startswith("<!doctype html") and "</html>" in page
    assert '"source":"NEAT, run 0"' in page  # the page's title names the genome
    assert [p.name for p in tmp_path.iterdir()] == ["team.html"]  # no temporary left
    with pytest.raises(neatm.NeatmError):
        neatm.save_replay_html(spec, g, tmp_path / "no" / "such" / "dir.html", seed, generation)


def test_a_genome_that_cannot_drive_a_team_is_refused(root, results):
    spec, _ = results
    xor = neatm.load_spec(root + "/specs/xor.spec")
    pop = neatm.Population(xor.neat_def("neat"), 1)
    bodiless = pop.genome(0)
    with pytest.raises(neatm.NeatmError, match="no body"):
        neatm.World(spec, bodiless, seed=1)
    with pytest.raises(neatm.NeatmError, match="no body"):
        neatm.replay(spec, bodiless, 1, 0)
    with pytest.raises(neatm.NeatmError, match="gathering"):
        neatm.World(xor, bodiless, seed=1)
    with pytest.raises(ValueError):
        neatm.World(spec, champion_of(results[1], "neat", 0)[0])  # no seed given


def test_a_ctrl_c_while_stepping_stops_after_the_step(results):
    spec, out = results
    g, _ = champion_of(out, "neatm", 0)
    w = neatm.World(spec, g, seed=9)
    steps = []

    def controller(robot, s):
        if robot == 0:
            steps.append(w.steps)
            if len(steps) == 3:
                signal.raise_signal(signal.SIGINT)
        return 0.9, 0.8
    with pytest.raises(KeyboardInterrupt):
        w.step(50, controller=controller)
    assert w.steps == 3  # the step it came in finished, no more
