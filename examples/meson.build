executable('xor_api', 'xor_api.c', dependencies : neatm_dep)
# The task of examples/own_task.c two ways: linked into a program of its own, and as a plugin
# the neatm command loads (--plugin FILE, NEATM_PLUGINS): name_prefix '' makes it own_task.so.
own_task_exe = executable('own_task', 'own_task_program.c', 'own_task.c',
  dependencies : [neatm_dep, m_dep])
own_task_plugin = shared_module('own_task', 'own_task.c', name_prefix : '',
  dependencies : [neatm_dep, m_dep])
