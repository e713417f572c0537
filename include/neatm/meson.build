install_headers('neatm.h', 'rng.h', 'genome.h', 'network.h', 'neat.h', 'spec.h', 'experiment.h', 'sim.h',
                subdir : 'neatm')
