#include "run_checkpoint_policy.h"

checkpoint_policy checkpoint_policy_of(const neatm_spec *spec, double now)
{
    checkpoint_policy p;
    p.every_generations = spec->checkpoint_generations;
    p.every_seconds = spec->checkpoint_seconds;
    p.last = now;
    return p;
}

int checkpoint_policy_due(const checkpoint_policy *p, int gen, double now)
{
    return (p->every_generations > 0 && (gen + 1) % p->every_generations == 0) ||
           (p->every_seconds > 0 && now - p->last >= p->every_seconds);
}

void checkpoint_policy_written(checkpoint_policy *p, double now)
{
    p->last = now;
}
