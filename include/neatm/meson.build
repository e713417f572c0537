# The version comes from meson.build's project() alone.
version_conf = configuration_data()
version_conf.set('VERSION', meson.project_version())
configure_file(input : 'version.h.in', output : 'version.h', configuration : version_conf,
  install : true, install_dir : get_option('includedir') / 'neatm')

install_headers('neatm.h', 'export.h', 'task.h', 'gathering.h', 'rng.h', 'genome.h', 'network.h', 'neat.h', 'spec.h', 'experiment.h', 'sim.h', 'body.h', 'mpi.h', 'memory.h', 'status.h',
                subdir : 'neatm')
