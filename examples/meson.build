executable('xor_api', 'xor_api.c', dependencies : neatm_dep)
