/* The table of the NEAT core's extensions, and the calls of their hooks. Adding one is its
 * file and its line here. */
#include "neat_extension.h"
#include "morph.h"

const neat_extension *const neat_extensions[] = {
    &morph_extension, /* NEAT-M's sensor genes */
};
const int neat_n_extensions = (int)(sizeof neat_extensions / sizeof neat_extensions[0]);

int neat_extensions_check_def(const neatm_neat_def *def, neatm_status *status)
{
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->check_def(def, status))
            return -1;
    return 0;
}

int neat_extensions_inputs(const neatm_neat_def *def)
{
    for (int k = 0; k < neat_n_extensions; k++) {
        int n = neat_extensions[k]->active(def) ? neat_extensions[k]->inputs(def) : 0;
        if (n > 0)
            return n;
    }
    return 0;
}

void neat_extensions_start(const neatm_neat_def *def, neatm_rng *rng, neatm_genome *g)
{
    for (int k = 0; k < neat_n_extensions; k++)
        neat_extensions[k]->start(def, rng, g);
}

int neat_extensions_mutate(const neatm_neat_def *def, neatm_innovations *t, neatm_rng *rng,
                           neatm_genome *g)
{
    int changed = 0;
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->active(def))
            changed |= neat_extensions[k]->mutate(def, t, rng, g);
    return changed;
}

/* The active extensions' operators follow each other, in table order. */
int neat_extensions_operators(const neatm_neat_def *def, double *rates)
{
    int n = 0;
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->active(def))
            n += neat_extensions[k]->operators(def, rates + n);
    return n;
}

int neat_extensions_apply_operator(const neatm_neat_def *def, neatm_innovations *t,
                                   neatm_rng *rng, neatm_genome *g, int op)
{
    double rates[NEAT_MAX_EXTENSION_OPS];
    for (int k = 0; k < neat_n_extensions; k++) {
        if (!neat_extensions[k]->active(def))
            continue;
        int n = neat_extensions[k]->operators(def, rates);
        if (op < n)
            return neat_extensions[k]->apply_operator(def, t, rng, g, op);
        op -= n;
    }
    return 0;
}

void neat_extensions_node_unlinked(const neatm_neat_def *def, neatm_genome *g, int node)
{
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->active(def))
            neat_extensions[k]->node_unlinked(def, g, node);
}

double neat_extensions_distance(const neatm_neat_def *def, const neatm_genome *a,
                                const neatm_genome *b)
{
    double d = 0.0;
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->active(def))
            d += neat_extensions[k]->distance(def, a, b);
    return d;
}

int neat_extensions_fit(const neatm_neat_def *def, const neatm_genome *g, neatm_status *status)
{
    for (int k = 0; k < neat_n_extensions; k++)
        if (neat_extensions[k]->fits(def, g, status))
            return -1;
    return 0;
}

int neat_extensions_below_counters(const neatm_genome *g, const neatm_innovations *t)
{
    for (int k = 0; k < neat_n_extensions; k++)
        if (!neat_extensions[k]->below_counters(g, t))
            return 0;
    return 1;
}
