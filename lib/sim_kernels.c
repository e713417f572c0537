/* The sensing kernels, portable: one candidate at a time (sim_kernels.h). */
#include "sim_candidates.h"
#include "sim_kernels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double sim_gather_portable(sim_candidates *seen, int n, double mx, double my, double r,
                           int self)
{
    const double *x = seen->x, *y = seen->y, *extent = seen->extent;
    double *bound = seen->bound;
    for (int j = 0; j < n; j++) {
        double dx = x[j] - mx, dy = y[j] - my;
        bound[j] = sqrt(dx * dx + dy * dy) - r - extent[j] - BOUND_SLACK;
    }
    if (self >= 0)
        bound[self] = INFINITY;
    double nearest = INFINITY;
    for (int j = 0; j < n; j++)
        nearest = bound[j] < nearest ? bound[j] : nearest;
    for (int j = n; j < sim_padded(n); j++)
        bound[j] = INFINITY;
    seen->n = n;
    return nearest;
}

int sim_filter_portable(const sim_candidates *seen, const cone *c, double limit,
                        uint64_t *passed)
{
    const int n = seen->n;
    int m = 0;
    for (int w = 0; w < sim_words(n); w++) {
        uint64_t bits = 0;
        for (int j = 64 * w; j < n && j < 64 * w + 64; j++) {
            double dx = seen->x[j] - c->ax, dy = seen->y[j] - c->ay, e = -seen->extent[j];
            uint64_t in = (seen->bound[j] <= limit) & (dx * -c->e1y + dy * c->e1x >= e) &
                          (dx * c->e2y - dy * c->e2x >= e); /* no branch */
            bits |= in << (j % 64);
        }
        passed[w] = bits;
        m += __builtin_popcountll(bits);
    }
    return m;
}

void sim_bins_portable(sim_candidates *seen, double top, double per_bin)
{
    const double *bound = seen->bound;
    int *bin = seen->bin;
    const int n = sim_padded(seen->n);
    for (int k = 0; k < n; k++) {
        double b = bound[k];
        double c = b > 0.0 ? b : 0.0;
        c = c < top ? c : top;
        int q = (int)(c * per_bin);
        bin[k] = q < SIM_SORT_BINS - 1 ? q : SIM_SORT_BINS - 1;
    }
}

int sim_use_vector(void)
{
#ifdef NEATM_HAVE_AVX2
    static int chosen = -1; /* looked up once; every thread finds the same */
    int c = __atomic_load_n(&chosen, __ATOMIC_RELAXED);
    if (c < 0) {
        const char *off = getenv("NEATM_NO_SIMD");
        c = !(off && *off && strcmp(off, "0")) && __builtin_cpu_supports("avx2");
        __atomic_store_n(&chosen, c, __ATOMIC_RELAXED);
    }
    return c;
#else
    return 0;
#endif
}
