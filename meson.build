project('neatm', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  # Warnings are errors in CI, test.sh and scripts/setup.sh (-Dwerror=true), not in users'
  # builds: a newer compiler's new warning must not stop an install.
  default_options : ['c_std=c99', 'warning_level=3', 'werror=false',
                     'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-ffp-contract=off', '-fno-math-errno', '-D_XOPEN_SOURCE=700', language : 'c')

m_dep = cc.find_library('m', required : true)
yaml_dep = dependency('yaml-0.1')
omp_dep = dependency('openmp')
# MPI only for lib/neat_eval_mpi.c (neatm run --mpi); without it --mpi says the build has none.
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
if not mpi_dep.found()
  message('MPI not found (or -Dmpi=disabled): neatm run --mpi is refused; everything else builds')
endif

inc = include_directories('include')

subdir('include/neatm')
subdir('lib')
if get_option('python_package')
  # What `pip install .` builds (pyproject.toml): the library inside the Python package, and
  # nothing of the C install (the command, headers, specs: `meson install` gives those).
  subdir('python')
  subdir_done()
endif
subdir('cli')
subdir('examples')
subdir('tests')

# The paper's specs and the analysis scripts, so that `neatm run PREFIX/share/neatm/specs/...`
# and `neatm report` work outside the repository.
install_subdir('specs', install_dir : get_option('datadir') / 'neatm')
install_subdir('analysis', install_dir : get_option('datadir') / 'neatm',
  exclude_directories : ['__pycache__'])
install_data('LICENSE', 'CITATION.cff', install_dir : get_option('datadir') / 'doc' / 'neatm')
