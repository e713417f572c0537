/* The candidates of one robot's sensing (docs/model.md 3.9): everything its cones may see,
 * with a lower bound on each one's distance from any point of its rim, and their near-to-far
 * order for bodies that scan sorted. */
#include "sim_candidates.h"
#include "sim_kernels.h"

#include <math.h>

/* A square's bounding radius: the radius of its half-plane rejection (sim_cone.h
 * cone_to_square uses the same value). */
static double square_extent(double half)
{
    return 1.4142135623730951 * half;
}

/* Writes the candidate at (x, y) into slot n: half is a block's half side, or negative for a
 * robot of radius r. Returns whether it is within reach, i.e. whether to keep it. */
static int put_candidate(sim_candidates *seen, int n, const sim_robot *me, double r,
                         double reach, double x, double y, double half)
{
    double dx = x - me->x, dy = y - me->y;
    double extent = half < 0.0 ? r : square_extent(half);
    double bound = sqrt(dx * dx + dy * dy) - r - extent - BOUND_SLACK;
    seen->x[n] = x;
    seen->y[n] = y;
    seen->half[n] = half;
    seen->extent[n] = extent;
    seen->bound[n] = bound;
    return bound <= reach;
}

/* Candidates from the grid's neighbour lists: those within the body's longest range (the
 * robot itself left out). */
static void gather_near(neatm_world *w, const sim_robot *me, int self,
                        const grid_entry *near_robots, int n_near_robots,
                        const grid_entry *near_blocks, int n_near_blocks)
{
    sim_candidates *seen = &w->seen;
    double r = w->radius, reach = sim_body_of(w, self)->max_range;
    int n = 0; /* branch-free: every candidate written, kept by advancing the count */
    for (int k = 0; k < n_near_robots; k++)
        if (near_robots[k].index != self)
            n += put_candidate(seen, n, me, r, reach, near_robots[k].x, near_robots[k].y, -1.0);
    for (int k = 0; k < n_near_blocks; k++)
        n += put_candidate(seen, n, me, r, reach, near_blocks[k].x, near_blocks[k].y,
                           near_blocks[k].half);
    seen->n = n;
}

double sim_gather(neatm_world *w, int self, const grid_entry *near_robots, int n_near_robots,
                  const grid_entry *near_blocks, int n_near_blocks)
{
    const sim_robot *me = &w->robots[self];
    sim_candidates *seen = &w->seen;
    if (!near_robots) { /* every object, straight from the world's position arrays */
#ifdef NEATM_HAVE_AVX2
        if (w->vector)
            return sim_gather_avx2(seen, &w->places, w->n_robots, w->n_blocks, me->x, me->y,
                                   w->radius, self);
#endif
        return sim_gather_portable(seen, &w->places, w->n_robots, w->n_blocks, me->x, me->y,
                                   w->radius, self);
    }
    gather_near(w, me, self, near_robots, n_near_robots, near_blocks, n_near_blocks);
    double nearest = INFINITY;
    for (int j = 0; j < seen->n; j++)
        nearest = seen->bound[j] < nearest ? seen->bound[j] : nearest;
    /* The padding: never seen (the vector filter reads whole groups of SIM_LANES). */
    for (int j = seen->n; j < sim_padded(seen->n); j++) {
        seen->x[j] = seen->y[j] = seen->extent[j] = 0.0;
        seen->half[j] = -1.0;
        seen->bound[j] = INFINITY;
    }
    return nearest;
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
