# The layers, one job a file: neat_* (genomes, networks, populations, their evaluation and
# extensions), morph_* (NEAT-M's sensor genes), spec_* (experiment specs), task_* (the task
# registry and the tasks), run_* (the runner and its files), sim_* (the gathering simulator).
neatm_sources = files(
  'rng.c', 'util.c', 'status.c', 'genome.c', 'genome_io.c', 'network.c', 'mutation.c', 'neat.c',
  'neat_extensions.c', 'neat_eval_backends.c', 'neat_eval_serial.c', 'neat_eval_openmp.c',
  'neat_eval_mpi.c', 'neat_inspect.c', 'neat_export.c', 'morph_genes.c', 'morph_io.c',
  'spec_defaults.c', 'spec_value.c', 'spec_schema.c', 'spec_load.c', 'spec_reference.c',
  'task_registry.c', 'task_xor.c', 'task_gathering.c', 'task_gathering_replay.c',
  'task_gathering_html.c', 'task_pole.c',
  'run_results.c', 'run_experiment.c', 'run_checkpoint.c', 'run_checkpoint_policy.c',
  'run_folder.c', 'run_progress.c',
  'foreign.c', # entry points for foreign callers (Python's ctypes), across the layers
  'sim_geom.c', 'sim_grid.c', 'sim_candidates.c', 'sim_kernels.c', 'sim_sensors.c',
  'sim_world.c', 'sim_place.c', 'sim_motion.c', 'sim_blocks.c', 'sim_svg.c', 'sim_check.c',
  'sim_types.c',
  'body.c', 'sensor_types.c', # the body module: the sensor types' table, one file a type:
  'sensor_ir.c', 'sensor_ultrasonic.c', 'sensor_light.c',
)

# The sensing kernels' AVX2 build (sim_kernels_avx2.c) is compiled alone with -mavx2 and called
# only when the CPU has AVX2 (sim_use_vector); elsewhere the portable kernels run alone.
sim_args = []
avx2_objects = []
if host_machine.cpu_family() == 'x86_64' and cc.has_argument('-mavx2')
  sim_args = ['-DNEATM_HAVE_AVX2']
  avx2_objects = static_library('neatm_kernels_avx2', 'sim_kernels_avx2.c',
    include_directories : inc, c_args : sim_args + ['-mavx2'], pic : true,
    gnu_symbol_visibility : 'hidden')
endif

commit_h = vcs_tag(command : ['git', '-C', meson.project_source_root(), 'describe', '--always',
                              '--dirty', '--abbrev=12'],
  input : 'commit.h.in', output : 'commit.h', fallback : 'unknown')

lib_kwargs = {
  'include_directories' : inc,
  'dependencies' : [m_dep, yaml_dep, omp_dep, mpi_dep],
  # NEATM_SPECS_DIR: where an include not found beside its spec is looked for (the
  # installed specs, so that `include: table1.spec` works from any folder).
  'link_whole' : avx2_objects,
  'c_args' : sim_args + (mpi_dep.found() ? ['-DNEATM_HAVE_MPI'] : []) + ['-DNEATM_SPECS_DIR="@0@"'.format(
    get_option('prefix') / get_option('datadir') / 'neatm' / 'specs')],
  'gnu_symbol_visibility' : 'hidden', # only what include/neatm marks NEATM_API leaves the .so
}

if get_option('python_package')
  # `pip install .` (pyproject.toml): libneatm alone, unversioned, inside the Python package
  # beside the ctypes loader that looks there first (python/meson.build installs the rest).
  py = import('python').find_installation(pure : false)
  neatm_python_lib = shared_library('neatm', neatm_sources, commit_h, kwargs : lib_kwargs,
    install : true, install_dir : py.get_install_dir() / 'neatm', install_tag : 'python-runtime')
  subdir_done()
endif

# Built once as objects; the tests link the static archive to reach internal functions.
neatm_libs = both_libraries('neatm', neatm_sources, commit_h, kwargs : lib_kwargs,
  version : meson.project_version(),
  install : true)

neatm_dep = declare_dependency(link_with : neatm_libs.get_shared_lib(),
  include_directories : inc, dependencies : [m_dep, omp_dep])
neatm_static_dep = declare_dependency(link_with : neatm_libs.get_static_lib(),
  include_directories : [inc, include_directories('.')],
  dependencies : [m_dep, yaml_dep, omp_dep, mpi_dep])

pkg = import('pkgconfig')
pkg.generate(neatm_libs.get_shared_lib(),
  name : 'neatm',
  description : 'NEAT and NEAT-M neuroevolution with a collective gathering simulator',
  subdirs : [])
