#include "neatm/spec.h"
#include "neatm/task.h"

#include <string.h>

neatm_spec neatm_default_spec(void)
{
    neatm_spec s;
    memset(&s, 0, sizeof s);
    strcpy(s.name, "spec");
    neatm_spec_set_task(&s, "xor");
    s.n_methods = 1;
    s.methods[0] = NEATM_METHOD_NEAT;
    s.runs = 1;
    s.generations = 100;
    s.seed = 1;
    s.threads = 0;
    s.stop_when_solved = 1;
    s.checkpoint_generations = 1;
    s.checkpoint_seconds = 0.0;
    s.neat = neatm_default_neat_def();
    return s;
}

const char *neatm_method_name(neatm_method method)
{
    return method == NEATM_METHOD_NEAT ? "neat" : method == NEATM_METHOD_NEATM ? "neatm" : "?";
}
