/* The candidates of one robot's sensing (docs/model.md 3.9): everything its cones may see,
 * with a lower bound on each one's distance from any point of its rim, and their near-to-far
 * order for bodies that scan sorted. */
#include "sim_candidates.h"
#include "sim_kernels.h"

#include <math.h>

double sim_gather_all(neatm_world *w, int self)
{
    const sim_robot *me = &w->robots[self];
#ifdef NEATM_HAVE_AVX2
    if (w->vector)
        return sim_gather_avx2(&w->seen, &w->places, w->n_robots, w->n_blocks, me->x, me->y,
                               w->radius, self);
#endif
    return sim_gather_portable(&w->seen, &w->places, w->n_robots, w->n_blocks, me->x, me->y,
                               w->radius, self);
}

void sim_order(sim_candidates *seen, double reach)
{
    int n = seen->n;
    int start[SIM_SORT_BINS + 1] = {0};
    double per_bin = SIM_SORT_BINS / (reach > 0.0 ? reach : 1.0);
    for (int k = 0; k < n; k++) {
        double bound = seen->bound[k];
        /* A bound beyond reach (or INFINITY) goes to the last bin, checked before the cast. */
        int b = bound > 0.0 ? bound < reach ? (int)(bound * per_bin) : SIM_SORT_BINS - 1 : 0;
        b = b < SIM_SORT_BINS ? b : SIM_SORT_BINS - 1;
        seen->bin[k] = (unsigned char)b;
        start[b + 1]++;
    }
    for (int b = 0; b < SIM_SORT_BINS; b++)
        start[b + 1] += start[b];
    for (int k = 0; k < n; k++)
        seen->order[start[seen->bin[k]]++] = k;
    double least = INFINITY;
    for (int k = n - 1; k >= 0; k--) {
        double bound = seen->bound[seen->order[k]];
        least = bound < least ? bound : least;
        seen->later_min[k] = least;
    }
}
