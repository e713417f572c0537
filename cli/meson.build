neatm_exe = executable('neatm', 'neatm.c', dependencies : neatm_dep, install : true)
