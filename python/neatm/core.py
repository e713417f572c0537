"""The Python face of libneatm: specs, experiments, genomes, populations and worlds.

Everything goes through the public C API (include/neatm/*.h) loaded with ctypes; see
_lib.py for the mirrored structs and how the library is found (NEATM_LIB, the source
tree's build/, pkg-config).
"""
import contextlib
import ctypes
import hashlib
import inspect
import json
import math
import os
import shutil
import signal
import subprocess
import threading
import time
import warnings
from collections import namedtuple

import numpy as np

from . import _lib

lib = _lib.load()
_libc = _lib.libc()
# The libneatm this package runs on (NEATM_LIB, else the one pip installed beside it, ...).
LIBRARY = os.path.abspath(lib._name)

# The tasks libneatm registers (a neatm_task starts with its name: C puts the first member at
# the struct's address).
TASKS = tuple(lib.neatm_task_at(i)[0].decode() for i in range(lib.neatm_task_count()))
METHODS = {"neat": 0, "neatm": 1}
NODE_KINDS = {0: "bias", 1: "input", 2: "hidden", 3: "output"}
SENSOR_TYPES = {t: lib.neatm_sensor_types(t)[0].decode()
                for t in range(lib.neatm_sensor_type_count())}
RUN_STATUS = {1: "could not write results", 2: "bad input (checkpoint or results folder)",
              3: "the results folder is in use by another neatm", 6: "internal error",
              130: "interrupted"}


class NeatmError(Exception):
    """Something libneatm refused; the message says why."""


class SpecError(NeatmError):
    """A spec that does not load: messages holds every error, each 'FILE:LINE:COL: message'."""

    def __init__(self, path, messages):
        self.path = path
        self.messages = list(messages)
        super().__init__("%s: %d error(s)\n%s" % (path, len(self.messages),
                                                  "\n".join(self.messages)))


class RunError(NeatmError):
    """neatm_experiment_run did not finish: status is its code (NEATM_STATUS_*)."""

    def __init__(self, status, message):
        self.status = status
        super().__init__("run failed (%d, %s)%s" % (status, RUN_STATUS.get(status, "?"),
                                                     ": " + message if message else ""))


def _status_text(status):
    """A neatm_status as the library formats it: 'FILE:LINE:COL: message', what is known."""
    size = _lib.STATUS_FILE_SIZE + _lib.STATUS_MESSAGE_SIZE + 32
    buf = ctypes.create_string_buffer(size)
    return lib.neatm_status_format(ctypes.byref(status), buf, size).decode("utf-8", "replace")


def _path(p):
    return os.fsencode(os.fspath(p))


def _c_text(write):
    """What write(FILE *) prints, as bytes (through open_memstream: no file between)."""
    buf, size = ctypes.c_void_p(), ctypes.c_size_t()
    fp = _libc.open_memstream(ctypes.byref(buf), ctypes.byref(size))
    if not fp:
        raise MemoryError("open_memstream failed")
    rc = write(fp)
    rc |= _libc.fclose(fp) != 0
    try:
        if rc:
            raise NeatmError("could not write the text")
        return ctypes.string_at(buf, size.value)
    finally:
        _libc.free(buf)


def _c_reader(data, read):
    """read(FILE *) on the bytes data (through fmemopen)."""
    buf = ctypes.create_string_buffer(data, len(data))
    fp = _libc.fmemopen(buf, max(1, len(data)), b"r")
    if not fp:
        raise MemoryError("fmemopen failed")
    try:
        return read(fp)
    finally:
        _libc.fclose(fp)


# --- Specs -----------------------------------------------------------------------------------

class Spec:
    """A resolved spec (neatm_spec). Make one with load_spec(); change it through overrides
    ('KEY=VALUE', validated by the loader) rather than through the struct."""

    def __init__(self, struct, path=None):
        self._s = struct
        self.path = path

    @property
    def struct(self):
        """A copy of the underlying neatm_spec, for reading its common fields (e.g.
        .neat.population); a task's own parameters are in gathering."""
        copy = _lib.Spec()
        ctypes.pointer(copy)[0] = self._s
        return copy

    @property
    def gathering(self):
        """A copy of the gathering task's parameters (neatm_gathering_params: epochs, sim,
        neatm), or None when the spec's task is another."""
        p = lib.neatm_gathering_of(ctypes.byref(self._s))
        if not p:
            return None
        copy = _lib.GatheringParams()
        ctypes.pointer(copy)[0] = p.contents
        return copy

    name = property(lambda self: self._s.name.decode())
    task = property(lambda self: lib.neatm_spec_task_name(ctypes.byref(self._s)).decode())
    methods = property(lambda self: [lib.neatm_method_name(self._s.methods[i]).decode()
                                     for i in range(self._s.n_methods)])
    runs = property(lambda self: self._s.runs)
    generations = property(lambda self: self._s.generations)
    seed = property(lambda self: self._s.seed)
    # Lifetimes per genome per generation: gathering's; None for a task without them.
    epochs = property(lambda self: self.gathering.epochs if self.gathering else None)
    stop_when_solved = property(lambda self: bool(self._s.stop_when_solved))
    threads = property(lambda self: lib.neatm_spec_threads(ctypes.byref(self._s)))

    @property
    def fingerprint(self):
        """What tells this spec's runs from another's (neatm_spec_fingerprint): the keys a
        resume may change (runs, generations, threads, checkpoints) left out."""
        return lib.neatm_spec_fingerprint(ctypes.byref(self._s))

    def run_seed(self, method, run):
        """The seed of run `run` of `method` ('neat' or 'neatm'): what run.txt records."""
        self._check_run(method, run)
        return lib.neatm_experiment_run_seed(ctypes.byref(self._s), METHODS[method], run)

    def neat_def(self, method):
        """The NEAT definition this spec gives method (neatm_experiment_def)."""
        self._check_run(method, 0)
        return lib.neatm_experiment_def(ctypes.byref(self._s), METHODS[method])

    def _check_run(self, method, run):
        if method not in self.methods:
            raise ValueError("the spec has no method %r (it has %s)" % (method, self.methods))
        if not isinstance(run, int) or not 0 <= run < self.runs:
            raise ValueError("run must be an int from 0 to %d, got %r" % (self.runs - 1, run))

    def __repr__(self):
        return "Spec(%r, task=%r, methods=%r, runs=%d, generations=%d, seed=%d)" % (
            self.name, self.task, self.methods, self.runs, self.generations, self.seed)


def _load(path, overrides):
    overrides = [_path(o) for o in overrides]
    arr = (ctypes.c_char_p * max(1, len(overrides)))(*overrides)
    spec, diag = _lib.Spec(), _lib.Diag()
    rc = lib.neatm_spec_load(_path(path), arr, len(overrides), ctypes.byref(spec),
                             ctypes.byref(diag))
    messages = [_status_text(diag.records[i]) for i in range(diag.count)]
    if diag.omitted:
        messages.append("... and %d more error(s)" % diag.omitted)
    lib.neatm_diag_free(ctypes.byref(diag))
    return rc, spec, messages


def validate_spec(path, overrides=()):
    """Every error of the spec at path (with overrides 'KEY=VALUE' applied), as
    'FILE:LINE:COL: message' strings; an empty list when it is valid."""
    rc, _, messages = _load(path, overrides)
    return [] if rc == 0 else messages or ["%s: does not load" % path]


def load_spec(path, overrides=()):
    """The spec at path, resolved, overrides 'KEY=VALUE' applied; SpecError if it is not
    valid."""
    rc, spec, messages = _load(path, overrides)
    if rc != 0:
        raise SpecError(os.fspath(path), messages)
    return Spec(spec, os.fspath(path))


# --- Experiments -----------------------------------------------------------------------------

Species = namedtuple("Species", "role id size min_fitness mean_fitness max_fitness")
Species.__doc__ = """One species of one generation: its population's role (0 but in a
heterogeneous team), its id (the same in every generation it lives), its size and its members'
least, mean and greatest fitness; a row of a run folder's species.csv."""

ProgressInfo = namedtuple("ProgressInfo", "method run runs job jobs generation generations "
                          "best_fitness solved run_finished elapsed_seconds mean_fitness "
                          "median_fitness min_fitness max_fitness species population")
ProgressInfo.__doc__ = """What run_experiment's and evolve's progress(info) are given after each
generation: where the run is (method, run of runs, job of jobs, generation of generations), the
run's best fitness so far and whether it is solved, run_finished on its last report, the
seconds since it started; of the generation just finished, its mean, median, least and greatest
fitness and its species (a tuple of Species); population is the Population itself under
evolve (None under run_experiment: C owns that one)."""


def _progress_callback(progress):
    """progress as progress(info). evolve's callbacks used to be progress(generation,
    population): one that takes two arguments is still called so, with a DeprecationWarning."""
    if progress is None:
        return None
    try:
        inspect.signature(progress).bind(None)
    except TypeError:
        try:
            inspect.signature(progress).bind(None, None)
        except TypeError:
            raise TypeError("progress must take one argument, a ProgressInfo") from None
        warnings.warn("progress(generation, population) is deprecated: take one ProgressInfo "
                      "(info.generation, info.population)", DeprecationWarning, stacklevel=3)
        return lambda info: progress(info.generation, info.population)
    except ValueError:  # a builtin without a signature: take it as progress(info)
        pass
    return progress


@contextlib.contextmanager
def _ctrl_c_recorded(raised, stop=None):
    """While C runs Python callbacks, a Ctrl-C must not raise: a KeyboardInterrupt raised as
    a callback starts is dropped by ctypes (the C loop goes on, that call's result left at
    zero). Python runs this handler instead, the next time it runs Python code; it records
    the interrupt in raised, for the caller to raise once C has returned, and sets stop."""
    if threading.current_thread() is not threading.main_thread():
        yield  # signals are the main thread's
        return

    def on_ctrl_c(_sig, _frame):
        if stop is not None:
            stop.value = 1
        if not any(isinstance(e, KeyboardInterrupt) for e in raised):
            raised.append(KeyboardInterrupt())

    previous = signal.signal(signal.SIGINT, on_ctrl_c)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def run_experiment(spec, out_dir, progress=None, only=None, resume=False, force=False):
    """Run the spec into the results folder out_dir, as `neatm run` does. progress, if given,
    is called after every generation with a ProgressInfo (as evolve's); an exception it raises stops the
    run at its next safe point, with a valid checkpoint, and is raised here. So does a Ctrl-C
    (KeyboardInterrupt), with or without progress: it is seen after the current generation.
    only=(METHOD, RUN) runs that run alone (summary.json is then left to summarize()).
    A folder (with only: a run folder) that holds results is refused unless resume, or force,
    which deletes them first (`neatm run --force`).
    Raises RunError if the run fails."""
    stop = ctypes.c_int(0)
    raised = []
    progress = _progress_callback(progress)

    def report(_ctx, p):
        p = p.contents
        try:
            if progress is None:
                return
            species = tuple(Species(s.role, s.id, s.size, s.min_fitness, s.mean_fitness,
                                    s.max_fitness)
                            for s in p.species_stats[:p.n_species_stats])
            progress(ProgressInfo(p.method.decode(), p.run, p.runs, p.job, p.jobs,
                                  p.generation, p.generations, p.best_fitness, bool(p.solved),
                                  bool(p.run_finished), p.elapsed_seconds, p.mean_fitness,
                                  p.median_fitness, p.min_fitness, p.max_fitness, species,
                                  None))
        except BaseException as e:  # noqa: B036 -- a Ctrl-C must stop the run too
            raised.append(e)
            stop.value = 1

    why = _lib.Status()
    opt = _lib.RunOptions()
    opt.out_dir = _path(out_dir)
    callback = _lib.PROGRESS_FN(report)
    opt.progress = callback
    opt.stop = ctypes.pointer(stop)
    if only is not None:
        method, run = only
        spec._check_run(method, run)
        opt.only_method = method.encode()
        opt.only_run = run
    opt.resume = 1 if resume else 0
    opt.force = 1 if force else 0
    opt.status = ctypes.pointer(why)
    with _ctrl_c_recorded(raised, stop):
        status = lib.neatm_experiment_run(ctypes.byref(spec._s), ctypes.byref(opt))
    if raised:
        raise raised[0]
    if status != 0:
        raise RunError(status, _status_text(why) if status != 130 else "")


def summarize(spec, out_dir):
    """Rebuild out_dir/summary.json from its finished run folders (`neatm summarize`)."""
    err = _lib.Status()
    if lib.neatm_experiment_summarize(ctypes.byref(spec._s), _path(out_dir), spec.threads,
                                      None, ctypes.byref(err)) != 0:
        raise NeatmError(_status_text(err))


def run_origin(run_txt):
    """(run seed, best generation) that a run folder's run.txt records, its checksum checked."""
    seed, best = ctypes.c_uint64(), ctypes.c_int()
    err = _lib.Status()
    rc = lib.neatm_run_origin(_path(run_txt), ctypes.byref(seed), ctypes.byref(best),
                              ctypes.byref(err))
    if rc != 0:
        raise NeatmError(_status_text(err) if rc < 0 else "%s: no such file" % run_txt)
    return seed.value, best.value


# --- Genomes and networks --------------------------------------------------------------------

class Genome:
    """A genome (neatm_genome). Owned ones (load_genome, copies) are freed with the object;
    a population's are views, valid until the population breeds or goes away."""

    def __init__(self, ptr, owner=None, valid=None):
        if not ptr:
            raise NeatmError("no genome")
        self._ptr = ptr
        self._owner = owner  # None: ours to destroy
        self._valid = valid  # for a view: says whether it still points at its genome

    @property
    def _p(self):
        if self._valid is not None and not self._valid():
            raise NeatmError("this genome was a view into a generation that is gone (the "
                             "population bred since): copy() a genome to keep it")
        return self._ptr

    def __del__(self):
        if getattr(self, "_owner", 1) is None and self._ptr:
            lib.neatm_genome_destroy(self._ptr)
            self._ptr = None

    fitness = property(lambda self: lib.neatm_genome_fitness(self._p))
    score = property(lambda self: lib.neatm_genome_score(self._p))
    solved = property(lambda self: bool(lib.neatm_genome_solved(self._p)))

    def copy(self):
        """An owned copy (of a population's genome, say, to keep past reproduce())."""
        g = lib.neatm_genome_create()
        lib.neatm_genome_copy(g, self._p)
        return Genome(g)

    @property
    def nodes(self):
        """Node genes: a structured array of (id, kind), kind one of NODE_KINDS."""
        p = self._p
        out = np.zeros(lib.neatm_genome_node_count(p),
                       dtype=[("id", np.int32), ("kind", np.uint8)])
        for i in range(len(out)):
            n = lib.neatm_genome_node(p, i)
            out[i] = (n.id, n.kind)
        return out

    @property
    def connections(self):
        """Connection genes: a structured array of (innov, src, dst, weight, enabled)."""
        p = self._p
        out = np.zeros(lib.neatm_genome_conn_count(p),
                       dtype=[("innov", np.int64), ("src", np.int32), ("dst", np.int32),
                              ("weight", np.float64), ("enabled", np.bool_)])
        for i in range(len(out)):
            c = lib.neatm_genome_conn(p, i)
            out[i] = (c.innov, c.src, c.dst, c.weight, bool(c.enabled))
        return out

    @property
    def hidden_nodes(self):
        return lib.neatm_genome_count_nodes(self._p, 2)

    @property
    def sensors(self):
        """The body's cone sensors: dicts of type, bearing, orientation, fov, range."""
        b = lib.neatm_genome_morphology(self._p)
        return [{"type": SENSOR_TYPES[s.type], "bearing": s.bearing,
                 "orientation": s.orientation, "fov": b.fov[s.type], "range": b.range[s.type]}
                for s in b.sensors[:b.n_sensors]]

    def check(self, n_inputs=0, n_outputs=0):
        """NeatmError with the first problem if the genome breaks an invariant
        (neatm_genome_check; 0 inputs or outputs: any number)."""
        err = _lib.Status()
        if lib.neatm_genome_check(self._p, n_inputs, n_outputs,
                                  ctypes.byref(err)):
            raise NeatmError(_status_text(err))

    def save(self, path):
        """Write the genome ('neatm-genome 1', exact) through a temporary name."""
        err = _lib.Status()
        if lib.neatm_genome_save(self._p, _path(path), ctypes.byref(err)) != 0:
            raise NeatmError(_status_text(err))

    def to_dot(self):
        """The network as a Graphviz digraph (what `neatm inspect --dot` prints): inputs and
        bias on the left, outputs on the right, blue positive and red negative weights,
        disabled links grey and dashed, line width by |weight|."""
        return _c_text(lambda fp: lib.neatm_genome_dot(self._p, fp)).decode()

    def draw(self, path, format=None):
        """The network drawn by Graphviz's dot into path, in format (default: path's
        extension: svg, png, pdf...). Returns path."""
        path = os.fspath(path)
        format = format or os.path.splitext(path)[1].lstrip(".") or "svg"
        dot = shutil.which("dot")
        if not dot:
            raise NeatmError("drawing a network needs Graphviz's dot (apt install graphviz); "
                             "Genome.to_dot() gives the text without it")
        out = subprocess.run([dot, "-T" + format, "-o", path], input=self.to_dot().encode(),
                             capture_output=True)
        if out.returncode != 0:
            raise NeatmError("dot -T%s failed: %s" % (format, out.stderr.decode().strip()))
        return path

    def network(self, slope):
        """The compiled network (neatm_network_compile), sigmoid steepness slope."""
        return Network(lib.neatm_network_compile(self._p, slope))

    def __repr__(self):
        p = self._p
        return "Genome(%d nodes, %d connections, %d sensors, fitness %g)" % (
            lib.neatm_genome_node_count(p), lib.neatm_genome_conn_count(p),
            lib.neatm_genome_morphology(p).n_sensors, lib.neatm_genome_fitness(p))


def load_genome(path):
    """The genome in a .genome file, checked; NeatmError naming the line if it is broken."""
    err = _lib.Status()
    ptr = lib.neatm_genome_load(_path(path), ctypes.byref(err))
    if not ptr:
        raise NeatmError(_status_text(err))  # it names the file
    return Genome(ptr)


class Network:
    """A compiled network. Owned when made by Genome.network(); a view inside evaluate."""

    def __init__(self, ptr, owned=True):
        if not ptr:
            raise NeatmError("no network")
        self._p = ptr
        self._owned = owned
        self.n_inputs = lib.neatm_network_inputs(ptr)
        self.n_outputs = lib.neatm_network_outputs(ptr)
        self._in = (ctypes.c_double * max(1, self.n_inputs))()
        self._out = (ctypes.c_double * max(1, self.n_outputs))()

    def __del__(self):
        if getattr(self, "_owned", False) and self._p:
            lib.neatm_network_destroy(self._p)
            self._p = None

    def activate(self, inputs):
        """One pass: n_inputs values in, a list of n_outputs values out."""
        if not self._p:
            raise NeatmError("this network was lent to one evaluation and is gone")
        if len(inputs) != self.n_inputs:
            raise ValueError("the network takes %d inputs, got %d" % (self.n_inputs,
                                                                       len(inputs)))
        for i, v in enumerate(inputs):
            self._in[i] = v
        lib.neatm_network_activate(self._p, self._in, self.n_inputs, self._out, self.n_outputs)
        return list(self._out[:self.n_outputs])


# --- Populations and a Python fitness --------------------------------------------------------

TrialInfo = namedtuple("TrialInfo", "run_seed generation genome_index trial")


def _as_eval(value):
    """A fitness function's answer: a number, or (fitness, score, solved)."""
    if isinstance(value, tuple):
        fitness, score, solved = value
    else:
        fitness, score, solved = value, 0.0, False
    fitness, score = float(fitness), float(score)
    if not math.isfinite(fitness) or fitness < 0:
        raise ValueError("a fitness must be finite and non-negative, got %r" % fitness)
    if not math.isfinite(score):
        raise ValueError("a score must be finite, got %r" % score)
    return fitness, score, bool(solved)


class Population:
    """A NEAT population (neatm_population) of a NeatDef (Spec.neat_def), seeded."""

    def __init__(self, neat_def, seed):
        err = _lib.Status()
        if lib.neatm_neat_def_check(ctypes.byref(neat_def), ctypes.byref(err)):
            raise NeatmError("bad NEAT definition: %s" % _status_text(err))
        self._adopt(lib.neatm_population_create(ctypes.byref(neat_def), seed), neat_def)

    def _adopt(self, ptr, neat_def):
        self._p = ptr
        self.slope = neat_def.slope
        self._bred = 0  # reproduce() calls: a genome view is of one generation
        self._evaluated = False  # evaluate() since the last reproduce(): not to be saved

    @classmethod
    def load(cls, neat_def, path):
        """The population save() wrote, checked against neat_def (the one it was made with):
        it goes on bit for bit as the saved one would have."""
        with open(path, "rb") as f:
            data = f.read()
        return cls._read(neat_def, data, os.fspath(path))

    @classmethod
    def _read(cls, neat_def, data, name):
        err = _lib.Status()
        ptr = _c_reader(data, lambda fp: lib.neatm_population_read(
            ctypes.byref(neat_def), fp, ctypes.byref(err)))
        if not ptr:
            raise NeatmError("%s: %s" % (name, _status_text(err)))
        pop = cls.__new__(cls)
        pop._adopt(ptr, neat_def)
        return pop

    def _text(self):
        if self._evaluated:
            raise NeatmError("a population is saved before evaluate() or after reproduce(), "
                             "not between them (what breeding needs of an evaluation is not "
                             "saved)")
        return _c_text(lambda fp: lib.neatm_population_write(self._p, fp))

    def save(self, path):
        """Write the whole population (genomes, species, innovation counters, random state;
        doubles exact) through a temporary name; Population.load() goes on from it bit for
        bit. Only before evaluate() or after reproduce()."""
        _atomic_write(path, self._text())

    def __del__(self):
        if getattr(self, "_p", None):
            lib.neatm_population_destroy(self._p)
            self._p = None

    size = property(lambda self: lib.neatm_population_size(self._p))
    generation = property(lambda self: lib.neatm_population_generation(self._p))
    species_count = property(lambda self: lib.neatm_population_species_count(self._p))
    best_index = property(lambda self: lib.neatm_population_best_index(self._p))

    @property
    def fitnesses(self):
        """Every genome's fitness (of the last evaluate()), a numpy array in genome order."""
        return np.array([self.genome(i).fitness for i in range(self.size)], dtype=np.float64)

    def species(self):
        """The species of the generation, a list of Species (role 0): after evaluate(), as
        species.csv has them (its members' sums in genome order, so the same doubles)."""
        n = self.species_count
        members = [[] for _ in range(n)]
        for i in range(self.size):
            members[lib.neatm_population_species_of(self._p, i)].append(
                lib.neatm_genome_fitness(lib.neatm_population_genome(self._p, i)))
        out = []
        for s, fit in enumerate(members):
            total = 0.0
            for f in fit:
                total += f
            out.append(Species(0, lib.neatm_population_species_id(self._p, s), len(fit),
                               min(fit), total / len(fit), max(fit)))
        return out

    def genome(self, index):
        if not 0 <= index < self.size:
            raise IndexError("genome %d of a population of %d" % (index, self.size))
        return self._view(lib.neatm_population_genome(self._p, index))

    def _view(self, ptr):
        """A view of one of this generation's genomes, refused once the population breeds."""
        bred = self._bred
        return Genome(ptr, owner=self, valid=lambda: self._bred == bred)

    def genomes(self):
        return [self.genome(i) for i in range(self.size)]

    @property
    def champion(self):
        """The best genome over every evaluated generation (a view)."""
        return Genome(lib.neatm_population_champion(self._p), owner=self)

    def evaluate(self, fitness):
        """Evaluate the generation with a Python function fitness(network, genome, trial) ->
        fitness, or (fitness, score, solved), through neatm_population_evaluate_into: the same
        trials and random streams as a C task. An exception it raises, or a Ctrl-C, is raised
        here once the generation is done (the genomes it failed on then score 0)."""
        raised = []

        def evaluate_into(_ctx, net, g, trial, out):
            network = Network(net, owned=False)
            try:
                t = trial.contents
                value = fitness(network, self._view(g),
                                TrialInfo(t.run_seed, t.generation, t.genome_index, t.trial))
                f, s, solved = _as_eval(value)
                out.contents.fitness, out.contents.score = f, s
                out.contents.solved = int(solved)
            except BaseException as e:  # noqa: B036 -- never unwind through C
                raised.append(e)
            finally:
                network._p = None  # C destroys it when this returns: a kept one is refused

        callback = _lib.EVALUATE_INTO_FN(evaluate_into)
        with _ctrl_c_recorded(raised):  # a Ctrl-C: raised once the generation is evaluated
            lib.neatm_population_evaluate_into(self._p, callback, None)
        self._evaluated = True
        if raised:
            raise raised[0]

    def reproduce(self):
        """Breed the next generation (genome views of this one become invalid)."""
        self._bred += 1
        self._evaluated = False
        lib.neatm_population_reproduce(self._p)


RunResult = namedtuple("RunResult", "method run seed generations evaluations solved "
                       "solve_generation best_fitness champion")


def _better_champion(g, than):
    """A run's champion rule (experiment.c): a solver beats a non-solver, else the fitter."""
    if g.solved != than.solved:
        return g.solved
    return g.fitness > than.fitness


def _median(values):
    """As generations.csv's median: the mean of the middle two of an even count."""
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


CHECKPOINT_MAGIC = b"neatm-python-checkpoint 1\n"


def _save_checkpoint(path, state, pop):
    """evolve's state after a reproduce(): a header line (JSON), the run's champion, the
    population, and a SHA-256 of all that, so a damaged file is refused, not half-read."""
    header = dict(state, best=float(state["best"]).hex(),
                  champion=state["champion"] is not None)
    body = CHECKPOINT_MAGIC + json.dumps(header, sort_keys=True).encode() + b"\n"
    if state["champion"] is not None:
        body += _c_text(lambda fp: lib.neatm_genome_write(state["champion"]._p, fp))
    body += pop._text()
    _atomic_write(path, body + b"checksum " + hashlib.sha256(body).hexdigest().encode() + b"\n")


def _load_checkpoint(path, spec, method, run, neat_def):
    path = os.fspath(path)
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(CHECKPOINT_MAGIC):
        raise NeatmError("%s: not a checkpoint of neatm.evolve (expected %r)"
                         % (path, CHECKPOINT_MAGIC.decode().strip()))
    body, sep, tail = data.rpartition(b"checksum ")
    if not sep or tail.strip().decode() != hashlib.sha256(body).hexdigest():
        raise NeatmError("%s: corrupted or truncated (checksum mismatch)" % path)
    header_line, rest = body[len(CHECKPOINT_MAGIC):].split(b"\n", 1)
    state = json.loads(header_line)
    want = {"method": method, "run": run, "seed": spec.run_seed(method, run),
            "spec": "%016x" % spec.fingerprint}
    for key, value in want.items():
        if state.get(key) != value:
            raise NeatmError("%s: belongs to another run (%s %r, this run's is %r)"
                             % (path, key, state.get(key), value))
    if state["generation"] > spec.generations:
        raise NeatmError("%s: already at generation %d, beyond the spec's %d"
                         % (path, state["generation"], spec.generations))
    err = _lib.Status()

    def read(fp):
        champion = None
        if state["champion"]:
            g = lib.neatm_genome_read(fp, ctypes.byref(err))
            if not g:
                raise NeatmError("%s: run champion: %s" % (path, _status_text(err)))
            champion = Genome(g)
        p = lib.neatm_population_read(ctypes.byref(neat_def), fp,
                                      ctypes.byref(err))
        if not p:
            raise NeatmError("%s: %s" % (path, _status_text(err)))
        pop = Population.__new__(Population)
        pop._adopt(p, neat_def)
        return champion, pop

    state["champion"], pop = _c_reader(rest, read)
    state["best"] = float.fromhex(state["best"])
    if pop.generation != state["generation"]:
        raise NeatmError("%s: its population is not at its generation" % path)
    return state, pop


def _atomic_write(path, data):
    path = os.fspath(path)
    tmp = "%s.tmp.%d.%s" % (path, os.getpid(), os.urandom(4).hex())
    try:
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def evolve(spec, fitness, method=None, run=0, progress=None, fitness_threshold=None,
           checkpoint=None, resume=False):
    """One run of spec's method (default: its first) with a Python fitness function (see
    Population.evaluate), as `neatm run` runs it: the same seed, the same evaluation count (up
    to and including the first solution), the same champion (a solver before a better
    fitness, the first found on a tie), the same stops (stop_when_solved, stop_at_fitness).

    fitness_threshold: a genome whose fitness reaches it is solved (whatever the function
    said), and the run stops after that generation, as neat-python's fitness_threshold.
    progress(info) is called after each generation with a ProgressInfo (as run_experiment's),
    info.population the evaluated Population.
    checkpoint: a file the run's whole state is saved to after every generation but the last
    (and removed when the run ends); with resume=True, a run goes on from it if it is there,
    bit for bit as if it had never stopped; without, an existing one is refused (NeatmError),
    not overwritten. An exception raised by progress still leaves the
    checkpoint of the generation it was called for."""
    method = method or spec.methods[0]
    seed = spec.run_seed(method, run)
    neat_def = spec.neat_def(method)
    progress = _progress_callback(progress)
    if fitness_threshold is not None:
        if isinstance(fitness_threshold, bool) or not isinstance(fitness_threshold, (int, float)) \
                or not math.isfinite(fitness_threshold):
            raise ValueError("fitness_threshold must be a finite number, got %r"
                             % (fitness_threshold,))
    state, pop = None, None
    if not resume and checkpoint is not None and os.path.exists(checkpoint):
        # A stopped run's state is not thrown away unasked (as `neatm run` refuses a folder
        # with results unless --resume or --force).
        raise NeatmError("%s: a checkpoint is there already: resume=True goes on from it; "
                         "remove it to start anew" % (checkpoint,))
    if resume and checkpoint is not None and os.path.exists(checkpoint):
        state, pop = _load_checkpoint(checkpoint, spec, method, run, neat_def)
    if state is None:
        pop = Population(neat_def, seed)
        state = {"method": method, "run": run, "seed": seed, "spec": "%016x" % spec.fingerprint,
                 "generation": 0, "evaluations": 0, "solved_at": None, "best": -1.0,
                 "champion": None}
    started = time.monotonic()
    generation = state["generation"]
    for generation in range(state["generation"], spec.generations):
        pop.evaluate(fitness)
        genomes = pop.genomes()
        if fitness_threshold is not None:
            for g in genomes:
                if g.fitness >= fitness_threshold:
                    lib.neatm_genome_set_solved(g._p, 1)
        if state["solved_at"] is None:
            first = next((i for i, g in enumerate(genomes) if g.solved), None)
            if first is not None:
                state["solved_at"] = (generation, state["evaluations"] + first + 1)
        state["evaluations"] += len(genomes)
        for g in genomes:
            if state["champion"] is None or _better_champion(g, state["champion"]):
                state["champion"] = g.copy()
        fit = [g.fitness for g in genomes]
        state["best"] = max(state["best"], max(fit))
        solved = state["solved_at"] is not None
        reached = spec.struct.stop_at_fitness > 0 and max(fit) >= spec.struct.stop_at_fitness
        last = (generation + 1 == spec.generations or reached or
                (solved and (spec.stop_when_solved or fitness_threshold is not None)))
        try:
            if progress:
                total = 0.0
                for f in fit:
                    total += f
                progress(ProgressInfo(method, run, spec.runs, 0, 1, generation,
                                      spec.generations, state["best"], solved, last,
                                      time.monotonic() - started, total / len(fit),
                                      _median(fit), min(fit), max(fit), tuple(pop.species()),
                                      pop))
        finally:
            if not last:
                pop.reproduce()
                state["generation"] = generation + 1
                if checkpoint is not None:
                    _save_checkpoint(checkpoint, state, pop)
        if last:
            break
    if checkpoint is not None and os.path.exists(checkpoint):
        os.remove(checkpoint)  # the run is over: nothing to go on from
    solved_at = state["solved_at"]
    return RunResult(method, run, seed, generation + 1,
                     solved_at[1] if solved_at else state["evaluations"],
                     solved_at is not None, solved_at[0] if solved_at else -1, state["best"],
                     state["champion"])


# --- Worlds ----------------------------------------------------------------------------------

ROBOT_DTYPE = np.dtype([("x", np.float64), ("y", np.float64), ("heading", np.float64),
                        ("block", np.int32)])
BLOCK_DTYPE = np.dtype([("x", np.float64), ("y", np.float64), ("type", np.int32),
                        ("gathered", np.bool_), ("attached", np.int32),
                        ("sticky_side", np.int32)])


def _fitness_dict(f):
    return {"raw": f.raw, "normalized": f.normalized, "task_performance": f.task_performance,
            "value_gathered": f.value_gathered, "value_total": f.value_total, "steps": f.steps,
            "all_gathered": bool(f.all_gathered)}


class World:
    """A gathering world of spec's arena with genome's body, every robot driven by genome's
    network as in evaluation. seed lays it out; or give run_seed, generation and epoch for
    the layout and move order that lifetime of a run had (neatm_replay_seeds): stepped to the
    end, it then scores what the run scored."""

    def __init__(self, spec, genome, seed=None, run_seed=None, generation=0, epoch=0):
        if spec.task != "gathering":
            raise NeatmError("a world needs a gathering spec; %r is %s" % (spec.name, spec.task))
        err = _lib.Status()
        if lib.neatm_replay_check(ctypes.byref(spec._s), genome._p,
                                  ctypes.byref(err)):
            raise NeatmError("the genome cannot drive a team: %s" % _status_text(err))
        if (seed is None) == (run_seed is None):
            raise ValueError("give either seed or run_seed (with generation and epoch)")
        order = seed
        if seed is None:
            layout, order_seed = ctypes.c_uint64(), ctypes.c_uint64()
            lib.neatm_replay_seeds(ctypes.byref(spec._s), run_seed, generation, epoch,
                                   ctypes.byref(layout), ctypes.byref(order_seed))
            seed, order = layout.value, order_seed.value
        self.seed = seed
        self._spec = spec
        self._genome = genome.copy()
        # The network evaluation drives it with: recurrent under neat.recurrent, the def's bias.
        self._net = Network(lib.neatm_network_compile_for(ctypes.byref(spec._s.neat),
                                                          self._genome._p))
        self._body = lib.neatm_genome_morphology(self._genome._p)
        self._w = lib.neatm_world_create(ctypes.byref(spec.gathering.sim),
                                         ctypes.byref(self._body),
                                         seed, ctypes.byref(err))
        if not self._w:
            raise NeatmError("cannot make the world: %s" % _status_text(err))
        lib.neatm_world_seed_order(self._w, order)  # a run's lifetime: its move order too
        self.n_inputs = lib.neatm_morphology_inputs(ctypes.byref(self._body))
        # Evaluation's controller: under neat.recurrent each robot keeps its own state.
        nets = (ctypes.c_void_p * 1)(ctypes.cast(self._net._p, ctypes.c_void_p))
        self._driver = lib.neatm_gathering_driver_create(nets, 1,
                                                         lib.neatm_world_robot_count(self._w))
        if not self._driver:
            raise NeatmError("cannot drive the world's robots")
        self._controller = ctypes.cast(lib.neatm_gathering_driver_controller, ctypes.c_void_p)

    def __del__(self):
        if getattr(self, "_driver", None):
            lib.neatm_gathering_driver_destroy(self._driver)
            self._driver = None
        if getattr(self, "_w", None):
            lib.neatm_world_destroy(self._w)
            self._w = None

    def step(self, steps=1, controller=None):
        """Step every robot and block steps times (fewer if the lifetime ends). controller, if
        given, replaces the genome's network: controller(robot, sensors) -> (left, right), each
        in (0, 1), sensors a numpy array (cone sensors, then the ground sensor)."""
        ctx, fn, raised = self._driver, self._controller, []
        if controller is not None:
            def drive(_ctx, robot, sensors, n, out):
                try:
                    o = controller(robot, np.ctypeslib.as_array(sensors, (n,)).copy())
                    out[0], out[1] = float(o[0]), float(o[1])
                except BaseException as e:  # noqa: B036 -- never unwind through C
                    raised.append(e)
            callback = _lib.CONTROLLER_FN(drive)
            ctx, fn = None, ctypes.cast(callback, ctypes.c_void_p)
        with _ctrl_c_recorded(raised):  # a Ctrl-C: raised after the current step
            for _ in range(steps):
                if self.done or raised:
                    break
                lib.neatm_world_step(self._w, fn, ctx)
        if raised:
            raise raised[0]
        return self

    def run(self):
        """Step until the lifetime ends or every block is in."""
        while not self.done:
            self.step(1000)
        return self

    done = property(lambda self: bool(lib.neatm_world_done(self._w)))
    steps = property(lambda self: lib.neatm_world_steps(self._w))
    fitness = property(lambda self: _fitness_dict(lib.neatm_world_fitness(self._w)))
    hash = property(lambda self: lib.neatm_world_hash(self._w))

    @property
    def robots(self):
        """Every robot: a structured array of x, y, heading and the block it holds (-1)."""
        n = lib.neatm_world_robot_count(self._w)
        out = np.zeros(n, dtype=ROBOT_DTYPE)
        for i in range(n):
            r = lib.neatm_world_robot(self._w, i)
            out[i] = (r.x, r.y, r.heading, r.block)
        return out

    @property
    def blocks(self):
        """Every block: x, y (centre), type (0 small, 1 medium, 2 large), gathered, robots
        attached and sticky side (-1 none yet)."""
        n = lib.neatm_world_block_count(self._w)
        out = np.zeros(n, dtype=BLOCK_DTYPE)
        for i in range(n):
            b = lib.neatm_world_block(self._w, i)
            out[i] = (b.x, b.y, b.type, bool(b.gathered), b.attached, b.sticky_side)
        return out

    def sensors(self, robot=None):
        """What robot's sensors read now (cone sensors, then the ground sensor); without a
        robot, a (robots, inputs) array for all of them."""
        n = lib.neatm_world_robot_count(self._w)
        if robot is None:
            return np.array([self.sensors(i) for i in range(n)]).reshape(n, self.n_inputs)
        if not 0 <= robot < n:
            raise IndexError("robot %d of %d" % (robot, n))
        values = (ctypes.c_double * self.n_inputs)()
        lib.neatm_world_sense(self._w, robot, values)
        return np.array(values[:], dtype=np.float64)

    def save_svg(self, path):
        """An SVG picture of the world now."""
        _write_through_file(path, lambda fp: lib.neatm_world_svg(self._w, fp))


# --- Replay ----------------------------------------------------------------------------------

def _write_through_file(path, draw):
    """draw(FILE *) into a temporary beside path, renamed over it only if everything worked:
    no half-written file."""
    path = os.fspath(path)
    tmp = os.path.join(os.path.dirname(os.path.abspath(path)), ".%s.neatm-py-tmp.%d.%s" % (
        os.path.basename(path), os.getpid(), os.urandom(4).hex()))
    fp = _libc.fopen(_path(tmp), b"wx")  # created as fopen creates files: 0666 less the umask
    if not fp:
        raise NeatmError("cannot write %s: %s" % (path, os.strerror(ctypes.get_errno())))
    try:
        rc = draw(fp)
        rc |= _libc.fclose(fp) != 0
        if rc:
            raise NeatmError("could not write %s" % path)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def replay(spec, genome, run_seed, generation):
    """Re-evaluate a gathering genome over the spec's epochs with the layouts generation
    `generation` of the run with seed run_seed used (run_origin() reads them from run.txt):
    a dict of fitness, raw, task_performance and each epoch's fitness."""
    out, err = _lib.ReplayResult(), _lib.Status()
    if lib.neatm_replay(ctypes.byref(spec._s), genome._p, run_seed, generation,
                        ctypes.byref(out), None, ctypes.byref(err)) != 0:
        raise NeatmError("cannot replay: %s" % _status_text(err))
    return {"epochs": out.epochs, "fitness": out.fitness, "raw": out.raw,
            "task_performance": out.task_performance,
            "epoch": [_fitness_dict(out.epoch[i])
                      for i in range(min(out.epochs, _lib.MAX_REPLAY_EPOCHS))]}


def save_replay_html(spec, genome, path, run_seed, generation, source=None):
    """The lifetimes of replay() (the first 64) as one self-contained HTML page that animates
    them, one at a time by choice; source, if given, names the genome in the page's title
    (e.g. "NEAT-M, run 3")."""
    err = _lib.Status()
    if spec.task != "gathering" or lib.neatm_replay_check(
            ctypes.byref(spec._s), genome._p, ctypes.byref(err)):
        raise NeatmError("cannot replay: %s" % (_status_text(err) or "not a gathering spec"))
    _write_through_file(path, lambda fp: lib.neatm_replay_html(
        ctypes.byref(spec._s), genome._p, run_seed, generation,
        None if source is None else str(source).encode(), fp, ctypes.byref(err)))
