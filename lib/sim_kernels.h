/* The sensing pass's two loops over every candidate (docs/model.md 3.9), each built twice:
 * portable C one candidate at a time (sim_kernels.c), and AVX2 four at a time
 * (sim_kernels_avx2.c, compiled alone with -mavx2 and called only when the CPU has it,
 * sim_use_vector). The two builds compute the same expressions lane by lane, without fused
 * multiply-add, so they write the same values; and both only prune, which changes no
 * reading anyway.
 * - gather: the bound of every object of the world (sim_places, read as it is) as a
 *   candidate of one robot.
 * - filter: which candidates one cone may see. A candidate passes when its bound is within
 *   the limit and the exact tests' own first test (sim_cone.h misses_cone, the same
 *   expressions) does not reject it, so that what fails changes no distance. */
#ifndef NEATM_SIM_KERNELS_H
#define NEATM_SIM_KERNELS_H

#include "sim_internal.h"

/* The candidate arrays are padded to a multiple of this with never-seen candidates. */
#define SIM_LANES 4

static inline int sim_padded(int n)
{
    return (n + SIM_LANES - 1) / SIM_LANES * SIM_LANES;
}

/* The n candidates of seen (x, y, extent filled and padded, as the world's places are) as
 * those of the robot at (mx, my) of radius r: each one's bound (sim_candidates.h
 * BOUND_SLACK) written, the padding's INFINITY, and robot self's (or -1) INFINITY too.
 * Returns the least bound. */
double sim_gather_portable(sim_candidates *seen, int n, double mx, double my, double r,
                           int self);
/* Writes which candidates cone c may see within limit to the bit set passed (sim_words of
 * the count: bit j % 64 of word j / 64 for candidate j, padding and beyond clear); returns
 * how many. */
int sim_filter_portable(const sim_candidates *seen, const cone *c, double limit,
                        uint64_t *passed);
/* Writes each candidate's bin of the near-to-far order to seen->bin (the padded count):
 * (int)(c * per_bin) for its bound c clamped to [0, top], at most SIM_SORT_BINS - 1. */
void sim_bins_portable(sim_candidates *seen, double top, double per_bin);
#ifdef NEATM_HAVE_AVX2
void sim_bins_avx2(sim_candidates *seen, double top, double per_bin);
double sim_gather_avx2(sim_candidates *seen, int n, double mx, double my, double r, int self);
int sim_filter_avx2(const sim_candidates *seen, const cone *c, double limit, uint64_t *passed);
#endif

#endif
