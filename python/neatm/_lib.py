"""libneatm through ctypes: the public structs of include/neatm/*.h, mirrored field for field,
and the prototypes of the public functions this package calls. Nothing here reaches past the
public headers: a genome and a network are opaque, read through their accessors;
tests/test_layout.py checks every mirrored struct's size and every field's offset against
the C compiler's.
"""
import ctypes
import ctypes.util
import os
import subprocess

c_double, c_int, c_int64, c_uint64 = ctypes.c_double, ctypes.c_int, ctypes.c_int64, ctypes.c_uint64
P = ctypes.POINTER

MAX_SENSORS = 16
MAX_SENSOR_TYPES = 8  # per-type arrays' room (NEATM_MAX_SENSOR_TYPES); the types: neatm_sensor_type_count
MAX_METHODS = 2
MAX_REPLAY_EPOCHS = 64
TASK_VALUES = 4
TASK_PARAMS_SIZE = 4096


class Dist(ctypes.Structure):
    _fields_ = [("kind", c_int), ("a", c_double), ("b", c_double)]


class Sensor(ctypes.Structure):
    _fields_ = [("type", c_int), ("bearing", c_double), ("orientation", c_double)]


class Morphology(ctypes.Structure):
    _fields_ = [("n_sensors", c_int), ("sensors", Sensor * MAX_SENSORS),
                ("fov", c_double * MAX_SENSOR_TYPES), ("range", c_double * MAX_SENSOR_TYPES)]


class MorphDef(ctypes.Structure):
    _fields_ = [
        ("mode", c_int),
        ("position_mutation", c_double), ("fov_range_mutation", c_double),
        ("number_mutation", c_double),
        ("position_dist", Dist), ("fov_range_dist", Dist),
        ("add_ir", c_double), ("add_type", c_double * MAX_SENSOR_TYPES),
        ("new_link_density", c_double),
        ("weight_sigma", c_double * MAX_SENSOR_TYPES),
        ("start_sensors", c_int * MAX_SENSOR_TYPES),
        ("max_sensors", c_int), ("min_spacing", c_double),
        ("fov_min", c_double), ("fov_max", c_double),
        ("range_min", c_double), ("range_max", c_double),
        ("c4", c_double), ("c5", c_double), ("c6", c_double), ("c7", c_double),
        ("remove_sensor", c_int), ("new_sensor_linked", c_int),
        ("rate_position", c_double), ("rate_fov_range", c_double), ("rate_number", c_double),
        ("fixed", Morphology),
    ]


class NeatDef(ctypes.Structure):
    _fields_ = [
        ("n_inputs", c_int), ("n_outputs", c_int), ("population", c_int), ("trials", c_int),
        ("threads", c_int), ("bias", c_int), ("bias_weight", c_double),
        ("initial_density", c_double),
        ("weight_init", Dist), ("weight_min", c_double), ("weight_max", c_double),
        ("c1", c_double), ("c2", c_double), ("c3", c_double), ("compat_threshold", c_double),
        ("normalize", c_int), ("normalize_min_genes", c_int),
        ("stagnation", c_int), ("elitism_min_size", c_int), ("survival_threshold", c_double),
        ("weight_mutation", c_double), ("weight_perturb", c_double),
        ("weight_perturb_dist", Dist), ("disable_inherit", c_double),
        ("mutation_only", c_double), ("mate_only", c_double), ("interspecies", c_double),
        ("add_node", c_double), ("add_link", c_double), ("remove_link", c_double),
        ("weight_mutation_scope", c_int), ("variation", c_int),
        ("rate_crossover", c_double), ("rate_weights", c_double), ("rate_add_node", c_double),
        ("rate_add_link", c_double), ("rate_remove_link", c_double),
        ("weight_proportion", c_double),
        ("slope", c_double), ("recurrent", c_int), ("morph", MorphDef),
        ("solution_candidate", c_int), ("crossover_average", c_double),
        ("weights_after_failed_structure", c_int), ("elitism_by_offspring", c_int),
        ("representative_champion", c_int), ("bias_value", c_double),
        ("split_old_below", c_int), ("species_target", c_int), ("compat_adjust", c_double),
        ("elite_share", c_double), ("reevaluate_elites", c_int),
    ]


class SimDef(ctypes.Structure):
    _fields_ = [
        ("width", c_double), ("height", c_double),
        ("zone_x0", c_double), ("zone_y0", c_double), ("zone_x1", c_double),
        ("zone_y1", c_double),
        ("robots", c_int), ("blocks", c_int * 3), ("block_size", c_double * 3),
        ("block_needed", c_int * 3), ("block_value", c_double * 3),
        ("robot_diameter", c_double), ("grip_distance", c_double), ("max_step", c_double),
        ("motion", c_int), ("wheel_base", c_double), ("steps", c_int),
        ("wait_for_help", c_int), ("robots_in_zone", c_int), ("spatial_hash", c_int),
        ("sensing", c_int), ("ir_response", c_int), ("grip", c_int), ("grip_width", c_double),
        ("energy_capacity", c_double), ("energy_per_sensor", c_double),
        ("energy_per_range", c_double), ("energy_per_fov", c_double),
    ]


class TaskParams(ctypes.Union):
    """The room for a task's own parameter struct inside neatm_spec: opaque here, read
    through the task's accessor (neatm_gathering_of for gathering)."""
    _fields_ = [("align_ll", ctypes.c_longlong), ("align_ld", ctypes.c_longdouble),
                ("align_p", ctypes.c_void_p), ("bytes", ctypes.c_ubyte * TASK_PARAMS_SIZE)]


class Spec(ctypes.Structure):
    _fields_ = [
        ("name", ctypes.c_char * 128),
        ("task", ctypes.c_void_p),  # const neatm_task *: named by neatm_spec_task_name
        ("n_methods", c_int),
        ("methods", c_int * MAX_METHODS), ("runs", c_int), ("generations", c_int),
        ("seed", c_uint64), ("threads", c_int), ("stop_when_solved", c_int),
        ("stop_at_fitness", c_double),
        ("checkpoint_generations", c_int), ("checkpoint_seconds", c_double),
        ("neat", NeatDef), ("task_params", TaskParams),
    ]


class FixedBody(ctypes.Structure):
    _fields_ = [("ir_at_180", c_int), ("fov", c_double * MAX_SENSOR_TYPES),
                ("range", c_double * MAX_SENSOR_TYPES)]


class GatheringParams(ctypes.Structure):
    _fields_ = [("epochs", c_int), ("layouts", c_int), ("fixed_body", FixedBody),
                ("sim", SimDef), ("neatm", MorphDef),
                ("neatm_initial_density", c_double), ("roles", c_int),
                ("neatm_rate_crossover", c_double), ("neatm_rate_weights", c_double),
                ("neatm_rate_add_node", c_double), ("neatm_rate_add_link", c_double),
                ("neatm_rate_remove_link", c_double), ("neatm_weight_proportion", c_double),
                ("orders", c_int)]


STATUS_MESSAGE_SIZE = 1024  # NEATM_STATUS_MESSAGE_SIZE
STATUS_FILE_SIZE = 512      # NEATM_STATUS_FILE_SIZE


class Status(ctypes.Structure):
    _fields_ = [("code", c_int), ("message", ctypes.c_char * STATUS_MESSAGE_SIZE),
                ("file", ctypes.c_char * STATUS_FILE_SIZE), ("line", c_int), ("column", c_int)]


class Diag(ctypes.Structure):
    _fields_ = [("count", c_int), ("records", P(Status)), ("omitted", c_int)]


class SpeciesStats(ctypes.Structure):
    _fields_ = [("role", c_int), ("id", c_int), ("size", c_int), ("min_fitness", c_double),
                ("mean_fitness", c_double), ("max_fitness", c_double)]


class Progress(ctypes.Structure):
    _fields_ = [
        ("method", ctypes.c_char_p), ("run", c_int), ("runs", c_int), ("job", c_int),
        ("jobs", c_int), ("generation", c_int), ("generations", c_int),
        ("best_fitness", c_double), ("solved", c_int), ("run_finished", c_int),
        ("elapsed_seconds", c_double), ("mean_fitness", c_double), ("species", c_int),
        ("best_hidden", c_int), ("mean_hidden", c_double), ("best_sensors", c_int),
        ("generation_seconds", c_double),
        ("min_fitness", c_double), ("median_fitness", c_double), ("max_fitness", c_double),
        ("n_species_stats", c_int), ("species_stats", P(SpeciesStats)),
    ]


PROGRESS_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, P(Progress))


class RunOptions(ctypes.Structure):
    _fields_ = [
        ("out_dir", ctypes.c_char_p), ("progress", PROGRESS_FN), ("progress_ctx", ctypes.c_void_p),
        ("stop", P(c_int)),  # volatile sig_atomic_t *: an int on every platform glibc has
        ("only_method", ctypes.c_char_p), ("only_run", c_int), ("resume", c_int),
        ("status", P(Status)), ("force", c_int), ("mirror", c_int),
    ]


class Genome(ctypes.Structure):
    """neatm_genome, opaque: only pointers to it, read through neatm_genome_* accessors."""


class Network(ctypes.Structure):
    """neatm_network, opaque: only pointers to it."""


class NodeGene(ctypes.Structure):
    _fields_ = [("id", c_int), ("kind", c_int)]


class ConnGene(ctypes.Structure):
    _fields_ = [("innov", c_int64), ("src", c_int), ("dst", c_int), ("weight", c_double),
                ("enabled", c_int), ("frozen", c_int)]


class Eval(ctypes.Structure):
    _fields_ = [("fitness", c_double), ("score", c_double), ("solved", c_int)]


class Rng(ctypes.Structure):
    _fields_ = [("s", c_uint64 * 4)]


class Trial(ctypes.Structure):
    _fields_ = [("run_seed", c_uint64), ("generation", c_int), ("genome_index", c_int),
                ("trial", c_int), ("rng", Rng), ("values", c_double * TASK_VALUES)]


EVALUATE_INTO_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, P(Network), P(Genome), P(Trial),
                                    P(Eval))
CONTROLLER_FN = ctypes.CFUNCTYPE(None, ctypes.c_void_p, c_int, P(c_double), c_int, P(c_double))


class RobotState(ctypes.Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("heading", c_double), ("block", c_int)]


class BlockState(ctypes.Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("type", c_int), ("gathered", c_int),
                ("attached", c_int), ("sticky_side", c_int)]


class Fitness(ctypes.Structure):
    _fields_ = [("raw", c_double), ("normalized", c_double), ("task_performance", c_double),
                ("value_gathered", c_double), ("value_total", c_double), ("steps", c_int),
                ("all_gathered", c_int)]


class ReplayResult(ctypes.Structure):
    _fields_ = [("epochs", c_int), ("fitness", c_double), ("raw", c_double),
                ("task_performance", c_double), ("epoch", Fitness * MAX_REPLAY_EPOCHS)]


# Each struct with its C name, for the layout test.
C_NAMES = {
    Dist: "neatm_dist", MorphDef: "neatm_morph_def", NeatDef: "neatm_neat_def",
    SimDef: "neatm_sim_def", Spec: "neatm_spec",
    GatheringParams: "neatm_gathering_params", Status: "neatm_status", Diag: "neatm_diag",
    Progress: "neatm_progress", RunOptions: "neatm_run_options", SpeciesStats: "neatm_species_stats",
    NodeGene: "neatm_node_gene", ConnGene: "neatm_conn_gene",
    Eval: "neatm_eval", Rng: "neatm_rng", Trial: "neatm_trial",
    Sensor: "neatm_sensor", Morphology: "neatm_morphology", RobotState: "neatm_robot_state",
    BlockState: "neatm_block_state", Fitness: "neatm_fitness", ReplayResult: "neatm_replay_result",
}

_vp, _cp, _sz = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t
# name: (restype, argtypes)
PROTOTYPES = {
    "neatm_default_spec": (Spec, []),
    "neatm_spec_load": (c_int, [_cp, P(_cp), c_int, P(Spec), P(Diag)]),
    "neatm_diag_free": (None, [P(Diag)]),
    "neatm_status_format": (_cp, [P(Status), _vp, _sz]),
    "neatm_method_name": (_cp, [c_int]),
    "neatm_spec_task_name": (_cp, [P(Spec)]),
    "neatm_task_count": (c_int, []),
    "neatm_task_at": (P(_cp), [c_int]),  # const neatm_task *: its first member is its name
    "neatm_sensor_type_count": (c_int, []),
    "neatm_sensor_types": (P(_cp), [c_int]),  # const neatm_sensor_type_info *: name first
    "neatm_gathering_of": (P(GatheringParams), [P(Spec)]),
    "neatm_spec_threads": (c_int, [P(Spec)]),
    "neatm_experiment_run": (c_int, [P(Spec), P(RunOptions)]),
    "neatm_experiment_summarize": (c_int, [P(Spec), _cp, c_int, _vp, P(Status)]),
    "neatm_experiment_def": (NeatDef, [P(Spec), c_int]),
    "neatm_experiment_run_seed": (c_uint64, [P(Spec), c_int, c_int]),
    "neatm_genome_load": (P(Genome), [_cp, P(Status)]),
    "neatm_genome_save": (c_int, [P(Genome), _cp, P(Status)]),
    "neatm_genome_create": (P(Genome), []),
    "neatm_genome_copy": (None, [P(Genome), P(Genome)]),
    "neatm_genome_destroy": (None, [P(Genome)]),
    "neatm_genome_check": (c_int, [P(Genome), c_int, c_int, P(Status)]),
    "neatm_genome_count_nodes": (c_int, [P(Genome), c_int]),
    "neatm_genome_node_count": (c_int, [P(Genome)]),
    "neatm_genome_node": (NodeGene, [P(Genome), c_int]),
    "neatm_genome_conn_count": (c_int, [P(Genome)]),
    "neatm_genome_conn": (ConnGene, [P(Genome), c_int]),
    "neatm_genome_morphology": (Morphology, [P(Genome)]),
    "neatm_genome_fitness": (c_double, [P(Genome)]),
    "neatm_genome_score": (c_double, [P(Genome)]),
    "neatm_genome_solved": (c_int, [P(Genome)]),
    "neatm_genome_set_solved": (None, [P(Genome), c_int]),
    "neatm_replay_check": (c_int, [P(Spec), P(Genome), P(Status)]),
    "neatm_replay": (c_int, [P(Spec), P(Genome), c_uint64, c_int, P(ReplayResult), _vp,
                             P(Status)]),
    "neatm_replay_html": (c_int, [P(Spec), P(Genome), c_uint64, c_int, _cp, _vp, P(Status)]),
    "neatm_replay_layout_seed": (c_uint64, [c_uint64, c_int, c_int]),
    "neatm_replay_seeds": (c_int, [P(Spec), c_uint64, c_int, c_int, P(c_uint64), P(c_uint64)]),
    "neatm_world_seed_order": (None, [_vp, c_uint64]),
    "neatm_run_origin": (c_int, [_cp, P(c_uint64), P(c_int), P(Status)]),
    "neatm_network_compile": (P(Network), [P(Genome), c_double]),
    "neatm_network_compile_for": (P(Network), [P(NeatDef), P(Genome)]),
    "neatm_network_destroy": (None, [P(Network)]),
    "neatm_network_inputs": (c_int, [P(Network)]),
    "neatm_network_outputs": (c_int, [P(Network)]),
    "neatm_network_activate": (c_int, [P(Network), P(c_double), c_int, P(c_double), c_int]),
    "neatm_neat_def_check": (c_int, [P(NeatDef), P(Status)]),
    "neatm_population_create": (_vp, [P(NeatDef), c_uint64]),
    "neatm_population_destroy": (None, [_vp]),
    "neatm_population_evaluate_into": (c_int, [_vp, EVALUATE_INTO_FN, _vp]),
    "neatm_population_reproduce": (None, [_vp]),
    "neatm_population_size": (c_int, [_vp]),
    "neatm_population_generation": (c_int, [_vp]),
    "neatm_population_species_count": (c_int, [_vp]),
    "neatm_population_species_of": (c_int, [_vp, c_int]),
    "neatm_population_species_id": (c_int, [_vp, c_int]),
    "neatm_population_write": (c_int, [_vp, _vp]),
    "neatm_population_read": (_vp, [P(NeatDef), _vp, P(Status)]),
    "neatm_spec_fingerprint": (c_uint64, [P(Spec)]),
    "neatm_genome_write": (c_int, [P(Genome), _vp]),
    "neatm_genome_read": (P(Genome), [_vp, P(Status)]),
    "neatm_genome_dot": (c_int, [P(Genome), _vp]),
    "neatm_population_genome": (P(Genome), [_vp, c_int]),
    "neatm_population_best_index": (c_int, [_vp]),
    "neatm_population_champion": (P(Genome), [_vp]),
    "neatm_morphology_check": (c_int, [P(Morphology), P(Status)]),
    "neatm_morphology_inputs": (c_int, [P(Morphology)]),
    "neatm_sim_def_check": (c_int, [P(SimDef), P(Status)]),
    "neatm_world_create": (_vp, [P(SimDef), P(Morphology), c_uint64, P(Status)]),
    "neatm_world_destroy": (None, [_vp]),
    "neatm_gathering_driver_create": (_vp, [P(_vp), c_int, c_int]),
    "neatm_gathering_driver_destroy": (None, [_vp]),
    "neatm_world_step": (None, [_vp, _vp, _vp]),
    "neatm_world_done": (c_int, [_vp]),
    "neatm_world_robot_count": (c_int, [_vp]),
    "neatm_world_block_count": (c_int, [_vp]),
    "neatm_world_steps": (c_int, [_vp]),
    "neatm_world_robot_steps_acted": (c_int64, [_vp]),
    "neatm_world_robot": (RobotState, [_vp, c_int]),
    "neatm_world_block": (BlockState, [_vp, c_int]),
    "neatm_world_sense": (None, [_vp, c_int, P(c_double)]),
    "neatm_world_fitness": (Fitness, [_vp]),
    "neatm_world_hash": (c_uint64, [_vp]),
    "neatm_world_svg": (c_int, [_vp, _vp]),
}


def _candidates():
    """Where libneatm may be, in order: $NEATM_LIB (an override: only there), the library
    `pip install` put inside this package, the build folder of the source tree this package
    sits in (python/ beside build/, for PYTHONPATH=python), pkg-config's libdir, the linker's
    search path."""
    if os.environ.get("NEATM_LIB"):
        yield os.environ["NEATM_LIB"]
        return
    here = os.path.dirname(os.path.abspath(__file__))
    yield os.path.join(here, "libneatm.so")
    if os.path.isdir(os.path.join(here, "..", "..", "lib")):  # a source tree's python/neatm
        yield os.path.join(here, "..", "..", "build", "lib", "libneatm.so")
    try:
        libdir = subprocess.run(["pkg-config", "--variable=libdir", "neatm"], check=True,
                                capture_output=True, text=True).stdout.strip()
        if libdir:
            yield os.path.join(libdir, "libneatm.so")
    except (OSError, subprocess.CalledProcessError):
        pass
    found = ctypes.util.find_library("neatm")
    if found:
        yield found


def load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path + " (no such file)")
            continue
        try:
            lib = ctypes.CDLL(path, use_errno=True)
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
            continue
        for name, (restype, argtypes) in PROTOTYPES.items():
            if not hasattr(lib, name):
                raise OSError("%s has no %s: a libneatm older than this package" % (path, name))
            fn = getattr(lib, name)
            fn.restype = restype
            fn.argtypes = argtypes
        return lib
    raise OSError("libneatm not found; set NEATM_LIB to the path of libneatm.so (tried: %s)"
                  % "; ".join(tried or ["nothing: set NEATM_LIB"]))


def libc():
    c = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
    c.fopen.restype = ctypes.c_void_p
    c.fopen.argtypes = [ctypes.c_char_p, ctypes.c_char_p]
    c.fclose.restype = c_int
    c.fclose.argtypes = [ctypes.c_void_p]
    # C text to and from Python bytes, without a file between (POSIX 2008).
    c.open_memstream.restype = ctypes.c_void_p
    c.open_memstream.argtypes = [P(ctypes.c_void_p), P(ctypes.c_size_t)]
    c.fmemopen.restype = ctypes.c_void_p
    c.fmemopen.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_char_p]
    c.free.restype = None
    c.free.argtypes = [ctypes.c_void_p]
    return c
