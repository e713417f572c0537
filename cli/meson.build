neatm_exe = executable('neatm', 'neatm.c', 'bench.c', dependencies : [neatm_dep, omp_dep, m_dep],
  install : true)
