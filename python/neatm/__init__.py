"""libneatm from Python: NEAT and NEAT-M, the gathering simulator, specs and results folders.

    import neatm
    spec = neatm.load_spec("specs/quick.spec", ["runs=1", "generations=5"])
    neatm.run_experiment(spec, "results/quick", progress=print)
    champion = neatm.load_genome("results/quick/neatm/run-00/champion.genome")
    world = neatm.World(spec, champion, seed=1)
    world.step(100); world.robots; world.blocks; world.sensors(0); world.fitness

`pip install .` (the repository root) puts libneatm inside the package; $NEATM_LIB overrides
it. neatm.LIBRARY says which one was loaded.
"""
from .core import (LIBRARY, METHODS, NODE_KINDS, SENSOR_TYPES, TASKS, Genome, NeatmError,
                   Network, Population, ProgressInfo, RunError, RunResult, Species, Spec,
                   SpecError, TrialInfo, World, evolve, load_genome, load_spec, replay,
                   run_experiment, run_origin, save_replay_html, summarize, validate_spec)

__version__ = "0.1.0"
__all__ = ["LIBRARY", "METHODS", "NODE_KINDS", "SENSOR_TYPES", "TASKS", "Genome", "NeatmError",
           "Network", "Population", "ProgressInfo", "RunError", "RunResult", "Species", "Spec",
           "SpecError", "TrialInfo", "World", "evolve", "load_genome", "load_spec", "replay",
           "run_experiment", "run_origin", "save_replay_html", "summarize", "validate_spec"]
