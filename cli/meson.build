# `neatm report` finds the analysis scripts installed beside the binary, else in the source
# tree (a binary in the build tree), else where meson install put them.
datadir_neatm = get_option('datadir') / 'neatm'
# dlopen, for tasks from shared objects (--plugin, NEATM_PLUGINS): in libc on glibc 2.34 on.
dl_dep = dependency('dl')
report_args = [
  '-DNEATM_DATADIR_FROM_PREFIX="@0@"'.format(datadir_neatm),
  '-DNEATM_SOURCE_DIR="@0@"'.format(meson.project_source_root()),
  '-DNEATM_INSTALLED_DATADIR="@0@"'.format(get_option('prefix') / datadir_neatm),
]
neatm_exe = executable('neatm', 'neatm.c', 'cli_args.c', 'cmd_run.c', 'cmd_spec.c',
  'cmd_bench.c', 'cmd_inspect.c', 'cmd_replay.c', 'cmd_export.c', 'cmd_summarize.c', 'cmd_report.c', 'bench.c',
  'progress.c', 'plugins.c', 'exit_status.c', dependencies : [neatm_dep, omp_dep, m_dep, dl_dep],
  c_args : report_args, install : true,
  # Installed, it finds libneatm beside itself (PREFIX/bin/../LIBDIR), so a prefix in a home
  # folder works without LD_LIBRARY_PATH or root, as HPC users install.
  install_rpath : '$ORIGIN/..' / get_option('libdir'))

# The man pages, from the binary's own help, so they cannot say other than `neatm help`:
# neatm(1) the commands and their options, neatm-spec(5) every spec key.
neatm_man1 = custom_target('neatm.1', output : 'neatm.1', command : [neatm_exe, 'help', '--man'],
  depends : neatm_libs.get_shared_lib(), # its text is the library's, relinked or not
  capture : true, install : true, install_dir : get_option('mandir') / 'man1')
neatm_man5 = custom_target('neatm-spec.5', output : 'neatm-spec.5',
  command : [neatm_exe, 'help', 'spec', '--man'],
  depends : neatm_libs.get_shared_lib(),
  capture : true, install : true, install_dir : get_option('mandir') / 'man5')
