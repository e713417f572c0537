#include "neatm/spec.h"

#include <string.h>

neatm_spec neatm_default_spec(void)
{
    neatm_spec s;
    memset(&s, 0, sizeof s);
    strcpy(s.name, "spec");
    s.task = NEATM_TASK_XOR;
    s.n_methods = 1;
    s.methods[0] = NEATM_METHOD_NEAT;
    s.runs = 1;
    s.generations = 100;
    s.seed = 1;
    s.threads = 0;
    s.stop_when_solved = 1;
    s.neat = neatm_default_neat_def();
    s.epochs = 5;
    s.sim = neatm_default_sim_def();
    s.neatm = neatm_default_morph_def();
    s.neatm_initial_density = 0.5;
    return s;
}

const char *neatm_method_name(neatm_method method)
{
    return method == NEATM_METHOD_NEAT ? "neat" : method == NEATM_METHOD_NEATM ? "neatm" : "?";
}

const char *neatm_task_name(neatm_task_kind task)
{
    return task == NEATM_TASK_XOR ? "xor" : task == NEATM_TASK_GATHERING ? "gathering" : "?";
}
