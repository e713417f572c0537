check_dep = dependency('check', required : get_option('tests'))
if not check_dep.found()
  message('Check not found (or -Dtests=disabled): the unit tests are skipped; the library and neatm still build')
endif

if check_dep.found()
  unit_tests = ['rng', 'genome', 'network', 'neat', 'spec', 'experiment', 'sim', 'sim_api', 'morph', 'gathering', 'resume', 'motion', 'push', 'energy', 'team', 'foreign', 'eval_threads', 'pole', 'roles', 'original', 'export', 'kernels', 'neat_code', 'elites', 'body', 'light', 'status']
  foreach name : unit_tests
    exe = executable('test_' + name, 'test_' + name + '.c', 'helpers.c',
      c_args : sim_args + ['-DSOURCE_ROOT="@0@"'.format(meson.project_source_root())],
      dependencies : [neatm_static_dep, check_dep])
    # CK_FORK=no: OpenMP's thread pool does not survive Check's fork of each test.
    test(name, exe, suite : 'unit', env : ['CK_FORK=no'],
      workdir : meson.current_build_dir(), timeout : 120)
  endforeach
  # The genome as a caller sees it: the public headers alone (no lib/ on the include path)
  # and the shared library, so a field a caller needs without an accessor fails to compile.
  genome_api = executable('test_genome_api', 'test_genome_api.c',
    dependencies : [neatm_dep, check_dep])
  test('genome_api', genome_api, suite : 'unit', env : ['CK_FORK=no'], timeout : 60)
  # Out of memory on purpose: under ASan, malloc must return NULL for a size beyond the
  # machine instead of stopping the process (ignored by the release build).
  memory = executable('test_memory', 'test_memory.c', 'helpers.c',
    dependencies : [neatm_static_dep, check_dep])
  test('memory', memory, suite : 'unit', timeout : 60,
    env : ['CK_FORK=no', 'ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1'])
  # The fuzz harnesses built as plain programs, each run on its seed corpus (tests/fuzz_replay.c).
  foreach harness : ['spec', 'expr', 'genome', 'checkpoint']
    exe = executable('fuzz_replay_' + harness,
      meson.project_source_root() / 'fuzz' / 'fuzz_' + harness + '.c', 'fuzz_replay.c',
      dependencies : [neatm_static_dep])
    test('fuzz_' + harness, exe, suite : 'unit', timeout : 120,
      args : [meson.project_source_root() / 'fuzz' / 'corpus' / harness])
  endforeach
  golden = executable('test_golden', 'test_golden.c', 'helpers.c',
    dependencies : [neatm_static_dep, check_dep])
  test('golden', golden, args : [meson.project_source_root()], suite : 'unit',
    env : ['CK_FORK=no'], timeout : 600)
  # The same results from the portable sensing kernels (lib/sim_kernels.h, issue 21).
  test('golden_no_simd', golden, args : [meson.project_source_root()], suite : 'unit',
    env : ['CK_FORK=no', 'NEATM_NO_SIMD=1'], timeout : 600)
endif

test('cli', find_program('test_cli.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 300)

test('analysis', find_program('test_analysis.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 300)

test('html', find_program('test_html.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 600)

test('layers', find_program('test_layers.sh'),
  args : [neatm_libs.get_static_lib()],
  suite : 'unit', timeout : 60)

test('own_task', find_program('test_own_task.sh'),
  args : [own_task_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 300)

# Tasks as plugins of the neatm command: examples/own_task.c's own_task.so, and two that are
# refused (no entry point; a task of another neatm's task.h).
plugin_without_entry = shared_module('plugin_without_entry', 'plugin_without_entry.c',
  name_prefix : '')
plugin_of_another_neatm = shared_module('plugin_of_another_neatm', 'plugin_of_another_neatm.c',
  name_prefix : '', dependencies : neatm_dep)
test('plugins', find_program('test_plugins.sh'),
  args : [neatm_exe.full_path(), own_task_plugin.full_path(), plugin_without_entry.full_path(),
          plugin_of_another_neatm.full_path(), meson.project_source_root()],
  depends : [own_task_plugin, plugin_without_entry, plugin_of_another_neatm],
  suite : 'unit', timeout : 300)

test('exports', find_program('test_exports.sh'),
  args : [neatm_libs.get_shared_lib(), meson.project_source_root()],
  suite : 'unit', timeout : 60)

# A real single-node Slurm (skipped unless root with slurm-wlm and munge installed; CI is).
test('slurm', find_program('test_slurm.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'slurm', timeout : 2400)

# The Python package (python/) on this build's library.
test('python', find_program('test_python.sh'),
  args : [neatm_libs.get_shared_lib().full_path(), neatm_exe.full_path(),
          meson.project_source_root(), meson.project_build_root() / 'include'],
  suite : 'python', timeout : 1200)

test('docs', find_program('test_docs.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root(), neatm_man1.full_path(),
          neatm_man5.full_path()],
  depends : [neatm_man1, neatm_man5], suite : 'unit', timeout : 120)

test('run_folder', find_program('test_run_folder.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 120)

# The light sensor (a sensor type added as one file) through the neatm command.
test('light_cli', find_program('test_light_cli.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 300)

test('progress', find_program('test_progress.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root()],
  suite : 'unit', timeout : 120)

# neatm run --mpi under a real mpirun, in a suite of its own (`meson test --suite mpi`);
# skipped, exit 77, where there is no mpirun.
test('mpi', find_program('test_mpi.sh'),
  args : [neatm_exe.full_path(), meson.project_source_root(), mpi_dep.found() ? 'mpi' : 'no-mpi'],
  suite : 'mpi', timeout : 900)
