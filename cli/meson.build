# `neatm report` finds the analysis scripts installed beside the binary, else in the source
# tree (a binary in the build tree), else where meson install put them.
datadir_neatm = get_option('datadir') / 'neatm'
report_args = [
  '-DNEATM_DATADIR_FROM_PREFIX="@0@"'.format(datadir_neatm),
  '-DNEATM_SOURCE_DIR="@0@"'.format(meson.project_source_root()),
  '-DNEATM_INSTALLED_DATADIR="@0@"'.format(get_option('prefix') / datadir_neatm),
]
neatm_exe = executable('neatm', 'neatm.c', 'cli_args.c', 'cmd_run.c', 'cmd_spec.c',
  'cmd_bench.c', 'cmd_inspect.c', 'cmd_replay.c', 'cmd_summarize.c', 'cmd_report.c', 'bench.c',
  dependencies : [neatm_dep, omp_dep, m_dep],
  c_args : report_args, install : true)
