install_headers('neatm.h', 'export.h', 'task.h', 'gathering.h', 'rng.h', 'genome.h', 'network.h', 'neat.h', 'spec.h', 'experiment.h', 'sim.h',
                subdir : 'neatm')
