/* A robot's sensing candidates (sim_candidates.c), in the world's `seen` scratch. */
#ifndef NEATM_SIM_CANDIDATES_H
#define NEATM_SIM_CANDIDATES_H

#include "sim_internal.h"

/* Bounds may undercut the exact distances by this much: rounding can never make a cone skip
 * something it would have seen (docs/model.md 3.9). */
#define BOUND_SLACK 1e-9
/* The bins of the near-to-far order (a counting sort by bound). */
#define SIM_SORT_BINS 32
/* A body sorts its candidates when at least SIM_SORT_MIN_WIDE of its cones are wide
 * (SIM_WIDE_HALF) and, per robot-step, when it has more than SIM_SORT_MIN_CANDIDATES: the
 * order's cost is then shared by enough early stops. */
#define SIM_SORT_MIN_WIDE 3
#define SIM_SORT_MIN_CANDIDATES 8

/* Fills w->seen with what robot self's cones may see: from the grid's neighbour lists, or
 * with NULL lists every object of the world; padded for the vector filter. Returns the least
 * bound (a lower bound on every candidate's distance). */
double sim_gather(neatm_world *w, int self, const grid_entry *near_robots, int n_near_robots,
                  const grid_entry *near_blocks, int n_near_blocks);
/* Orders the candidates near to far in bins of bound up to reach (order, later_min). */
void sim_order(sim_candidates *seen, double reach);

#endif
