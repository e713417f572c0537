executable('xor_api', 'xor_api.c', dependencies : neatm_dep)
own_task_exe = executable('own_task', 'own_task.c', dependencies : [neatm_dep, m_dep])
