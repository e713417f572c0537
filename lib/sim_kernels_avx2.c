/* The sensing kernels four candidates at a time in AVX2 (sim_kernels.h). This file alone is
 * compiled with -mavx2 (not -mfma: no fused multiply-add, so every lane rounds as the
 * portable kernels do), and only called when the CPU has AVX2 (sim_use_vector). */
#include "sim_candidates.h"
#include "sim_kernels.h"

#include <immintrin.h>
#include <math.h>

double sim_gather_avx2(sim_candidates *seen, int n, double mx, double my, double r, int self)
{
    /* The portable expression lane by lane: sqrt(dx * dx + dy * dy) - r - extent - slack. */
    const __m256d vmx = _mm256_set1_pd(mx), vmy = _mm256_set1_pd(my), vr = _mm256_set1_pd(r);
    const __m256d slack = _mm256_set1_pd(BOUND_SLACK);
    const double *x = seen->x, *y = seen->y, *extent = seen->extent;
    double *bound = seen->bound;
    for (int j = 0; j < n; j += SIM_LANES) { /* whole groups: the padding is there */
        __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + j), vmx);
        __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + j), vmy);
        __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
        __m256d b = _mm256_sub_pd(_mm256_sub_pd(_mm256_sub_pd(d, vr), _mm256_loadu_pd(extent + j)),
                                  slack);
        _mm256_storeu_pd(bound + j, b);
    }
    for (int j = n; j < sim_padded(n); j++)
        bound[j] = INFINITY;
    if (self >= 0)
        bound[self] = INFINITY;
    __m256d least = _mm256_set1_pd(INFINITY);
    for (int j = 0; j < n; j += SIM_LANES)
        least = _mm256_min_pd(least, _mm256_loadu_pd(bound + j));
    double lanes[SIM_LANES];
    _mm256_storeu_pd(lanes, least);
    double nearest = lanes[0];
    for (int l = 1; l < SIM_LANES; l++)
        nearest = lanes[l] < nearest ? lanes[l] : nearest;
    seen->n = n;
    return nearest;
}

int sim_filter_avx2(const sim_candidates *seen, const cone *c, double limit, uint64_t *passed)
{
    /* The portable filter's expressions lane by lane: dx * -e1y + dy * e1x >= -extent and
     * dx * e2y - dy * e2x >= -extent. */
    const __m256d ax = _mm256_set1_pd(c->ax), ay = _mm256_set1_pd(c->ay);
    const __m256d n1x = _mm256_set1_pd(-c->e1y), n1y = _mm256_set1_pd(c->e1x);
    const __m256d e2y = _mm256_set1_pd(c->e2y), e2x = _mm256_set1_pd(c->e2x);
    const __m256d lim = _mm256_set1_pd(limit), sign = _mm256_set1_pd(-0.0);
    /* The arrays in locals: the stores to passed[] would otherwise make the compiler load
     * seen's pointers again for every group. */
    const double *x = seen->x, *y = seen->y, *extent = seen->extent, *bound = seen->bound;
    const int n = seen->n;
    int m = 0;
    for (int w = 0; w < sim_words(n); w++) {
        /* Whole groups up to the padded count: the padding never passes. */
        int end = 64 * w + 64 < n ? 64 * w + 64 : n;
        uint64_t bits = 0;
        for (int j = 64 * w; j < end; j += SIM_LANES) {
            __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + j), ax);
            __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + j), ay);
            __m256d e = _mm256_xor_pd(_mm256_loadu_pd(extent + j), sign);
            __m256d s1 = _mm256_add_pd(_mm256_mul_pd(dx, n1x), _mm256_mul_pd(dy, n1y));
            __m256d s2 = _mm256_sub_pd(_mm256_mul_pd(dx, e2y), _mm256_mul_pd(dy, e2x));
            __m256d near = _mm256_cmp_pd(_mm256_loadu_pd(bound + j), lim, _CMP_LE_OQ);
            __m256d in = _mm256_and_pd(near, _mm256_and_pd(_mm256_cmp_pd(s1, e, _CMP_GE_OQ),
                                                           _mm256_cmp_pd(s2, e, _CMP_GE_OQ)));
            bits |= (uint64_t)_mm256_movemask_pd(in) << (j % 64);
        }
        passed[w] = bits;
        m += __builtin_popcountll(bits);
    }
    return m;
}

void sim_bins_avx2(sim_candidates *seen, double top, double per_bin)
{
    /* The portable expressions lane by lane: max_pd(b, 0) is b > 0 ? b : 0, min_pd(c, top)
     * is c < top ? c : top, cvttpd truncates as (int) does. */
    const __m256d zero = _mm256_setzero_pd(), vtop = _mm256_set1_pd(top);
    const __m256d vper = _mm256_set1_pd(per_bin);
    const __m128i last = _mm_set1_epi32(SIM_SORT_BINS - 1);
    const double *bound = seen->bound;
    int *bin = seen->bin;
    const int n = seen->n;
    for (int k = 0; k < n; k += SIM_LANES) {
        __m256d c = _mm256_min_pd(_mm256_max_pd(_mm256_loadu_pd(bound + k), zero), vtop);
        __m128i q = _mm256_cvttpd_epi32(_mm256_mul_pd(c, vper));
        _mm_storeu_si128((__m128i *)(bin + k), _mm_min_epi32(q, last));
    }
}
