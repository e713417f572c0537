/* A robot's sensing candidates (sim_candidates.c), in the world's `seen` scratch. */
#ifndef NEATM_SIM_CANDIDATES_H
#define NEATM_SIM_CANDIDATES_H

#include "sim_kernels.h"
#include "sim_internal.h"

#include <math.h>

/* Bounds may undercut the exact distances by this much: rounding can never make a cone skip
 * something it would have seen (docs/model.md 3.9). */
#define BOUND_SLACK 1e-9
/* A body sorts its candidates when at least SIM_SORT_MIN_WIDE of its cones are wide
 * (SIM_WIDE_HALF) and, per robot-step, when it has more than SIM_SORT_MIN_CANDIDATES: the
 * order's cost is then shared by enough early stops. */
#define SIM_SORT_MIN_WIDE 3
#define SIM_SORT_MIN_CANDIDATES 8

/* From this many candidates on, a cone filters them (sim_kernels.h) or scans them sorted;
 * fewer are scanned in one plain pass. */
#define SIM_FILTER_MIN_CANDIDATES 8

/* Fills w->seen with every object of the world as robot self's candidates, padded for the
 * vector filter. Returns the least bound. */
double sim_gather_all(neatm_world *w, int self);
/* A square's bounding radius: the radius of its half-plane rejection (sim_cone.h
 * cone_to_square uses the same value). */
static inline double square_extent(double half)
{
    return 1.4142135623730951 * half;
}

/* Writes the candidate at (x, y) into slot n: half is a block's half side, or negative for a
 * robot of radius r. Returns whether it is within reach, i.e. whether to keep it; *nearest
 * becomes the least bound written (one beyond reach changes no sensor's "anything in
 * range", sim_sensors.c). */
static inline int put_candidate(sim_candidates *seen, int n, const sim_robot *me, double r,
                         double reach, double x, double y, double half, double *nearest)
{
    double dx = x - me->x, dy = y - me->y;
    double extent = half < 0.0 ? r : square_extent(half);
    double bound = sqrt(dx * dx + dy * dy) - r - extent - BOUND_SLACK;
    seen->x[n] = x;
    seen->y[n] = y;
    seen->half[n] = half;
    seen->extent[n] = extent;
    seen->bound[n] = bound;
    *nearest = bound < *nearest ? bound : *nearest;
    return bound <= reach;
}

/* Fills w->seen with what robot self's cones may see from the grid's neighbour lists: those
 * within the body's longest range (the robot itself left out), padded for the vector filter
 * when there are enough for it to run. Returns the least bound (a lower bound on every
 * candidate's distance). Inline: it runs once a robot-step, for a few candidates. */
static inline double sim_gather_near(neatm_world *w, const sim_robot *me, int self,
                        const grid_entry *near_robots, int n_near_robots,
                        const grid_entry *near_blocks, int n_near_blocks)
{
    sim_candidates *seen = &w->seen;
    seen->x = seen->own_x; /* the scratch, not the world's places (sim_gather_all) */
    seen->y = seen->own_y;
    seen->half = seen->own_half;
    seen->extent = seen->own_extent;
    double r = w->radius, reach = sim_body_of(w, self)->max_range;
    int n = 0; /* branch-free: every candidate written, kept by advancing the count */
    double nearest = INFINITY;
    for (int k = 0; k < n_near_robots; k++)
        if (near_robots[k].index != self)
            n += put_candidate(seen, n, me, r, reach, near_robots[k].x, near_robots[k].y, -1.0,
                               &nearest);
    for (int k = 0; k < n_near_blocks; k++)
        n += put_candidate(seen, n, me, r, reach, near_blocks[k].x, near_blocks[k].y,
                           near_blocks[k].half, &nearest);
    seen->n = n;
    if (n >= SIM_FILTER_MIN_CANDIDATES)
        for (int j = n; j < sim_padded(n); j++) { /* never seen: the filter reads whole groups */
            seen->x[j] = seen->y[j] = seen->extent[j] = 0.0;
            seen->half[j] = -1.0;
            seen->bound[j] = INFINITY;
        }
    return nearest;
}


/* Orders the candidates near to far in bins of bound up to reach (head, next, edge); vector:
 * the bins through AVX2 (sim_kernels.h). The candidates must be padded (sim_padded). */
void sim_order(sim_candidates *seen, double reach, int vector);

#endif
