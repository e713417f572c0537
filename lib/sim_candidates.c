/* The candidates of one robot's sensing (docs/model.md 3.9): everything its cones may see,
 * with a lower bound on each one's distance from any point of its rim, and their near-to-far
 * order for bodies that scan sorted. */
#include "sim_candidates.h"
#include "sim_kernels.h"

#include <math.h>

double sim_gather_all(neatm_world *w, int self)
{
    const sim_robot *me = &w->robots[self];
    sim_candidates *seen = &w->seen;
    seen->x = w->places.x; /* every object as it is: only the bounds to work out */
    seen->y = w->places.y;
    seen->half = w->places.half;
    seen->extent = w->places.extent;
    int n = w->n_robots + w->n_blocks;
#ifdef NEATM_HAVE_AVX2
    if (w->vector)
        return sim_gather_avx2(seen, n, me->x, me->y, w->radius, self);
#endif
    return sim_gather_portable(seen, n, me->x, me->y, w->radius, self);
}

void sim_order(sim_candidates *seen, double reach, int vector)
{
    /* Bins of bound up to reach, clamped (a bound below 0 to the first bin, beyond reach or
     * INFINITY to the last): q = (int)(c * per_bin) for the clamped bound c (sim_bins_*).
     * Every bound of bin q >= 1 is at least (q - 0.5) / per_bin (c * per_bin rounded is at
     * least q, so c is above q (1 - 2^-52) / per_bin, and the edge rounded is below that);
     * bin 0 holds any bound, down to below 0. Each bin a list, filled in one pass: no counts,
     * no prefix sum, no scatter (the order within a bin changes no reading, only what is
     * tested first). */
    const double top = reach > 0.0 ? reach : 1.0, per_bin = SIM_SORT_BINS / top;
    if (seen->edge_reach != reach) {
        seen->edge_reach = reach;
        seen->edge[0] = -INFINITY;
        for (int q = 1; q < SIM_SORT_BINS; q++)
            seen->edge[q] = (q - 0.5) / per_bin;
    }
#ifdef NEATM_HAVE_AVX2
    if (vector)
        sim_bins_avx2(seen, top, per_bin);
    else
        sim_bins_portable(seen, top, per_bin);
#else
    (void)vector;
    sim_bins_portable(seen, top, per_bin);
#endif
    int *head = seen->head, *next = seen->next;
    for (int q = 0; q < SIM_SORT_BINS; q++)
        head[q] = -1;
    const int *bin = seen->bin;
    const int n = seen->n; /* in a local: next[] is int, as n is */
    for (int k = 0; k < n; k++) {
        int q = bin[k];
        next[k] = head[q];
        head[q] = k;
    }
}
