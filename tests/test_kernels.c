/* The sensing kernels (lib/sim_kernels.h): the AVX2 build writes what the portable one
 * writes, and the filter never drops a candidate the exact tests would see (issue 21). */
#include "helpers.h"
#include "sim_candidates.h"
#include "sim_cone.h"
#include "sim_kernels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX = 64 };

/* Robots then blocks, padded, as the world's sensing arrays (sim_internal.h sim_places). */
typedef struct scene {
    double x[MAX * 2], y[MAX * 2], half[MAX * 2], extent[MAX * 2];
    int nr, nb;
} scene;

typedef struct scratch {
    double bound[MAX * 2];
    uint64_t passed[(MAX * 2 + 63) / 64];
    int bin[MAX * 2];
    sim_candidates seen;
} scratch;

/* The candidates of a scene: its arrays, with this scratch's bounds. */
static void scratch_init(scratch *s, scene *sc)
{
    memset(s, 0, sizeof *s);
    s->seen.x = sc->x;
    s->seen.y = sc->y;
    s->seen.half = sc->half;
    s->seen.extent = sc->extent;
    s->seen.bound = s->bound;
    s->seen.passed = s->passed;
    s->seen.bin = s->bin;
}

/* A random arena of side 1 with up to MAX robots and blocks, some counts not a multiple of
 * the lanes. */
static void random_scene(scene *sc, neatm_rng *rng, double r)
{
    sc->nr = 1 + (int)(neatm_rng_uniform(rng) * (MAX - 1));
    sc->nb = (int)(neatm_rng_uniform(rng) * MAX);
    int n = sc->nr + sc->nb;
    for (int j = 0; j < n; j++) {
        sc->x[j] = neatm_rng_uniform(rng);
        sc->y[j] = neatm_rng_uniform(rng);
        sc->half[j] = j < sc->nr ? -1.0 : 0.005 + 0.005 * (int)(neatm_rng_uniform(rng) * 3);
        sc->extent[j] = j < sc->nr ? r : square_extent(sc->half[j]);
    }
    for (int j = n; j < sim_padded(n); j++) {
        sc->x[j] = sc->y[j] = sc->extent[j] = 0.0;
        sc->half[j] = -1.0;
    }
}

/* A cone on robot 0's rim, any bearing, orientation and FOV up to pi. */
static cone random_cone(const scene *sc, neatm_rng *rng, double r)
{
    double heading = 2 * M_PI * neatm_rng_uniform(rng), bearing = 2 * M_PI * neatm_rng_uniform(rng);
    double facing = bearing + (neatm_rng_uniform(rng) - 0.5) * M_PI;
    double half = 0.5 * (0.01 + neatm_rng_uniform(rng) * (M_PI - 0.01));
    cone c;
    c.ax = sc->x[0] + r * cos(heading + bearing);
    c.ay = sc->y[0] + r * sin(heading + bearing);
    c.ux = cos(heading + facing);
    c.uy = sin(heading + facing);
    c.e1x = cos(heading + facing - half);
    c.e1y = sin(heading + facing - half);
    c.e2x = cos(heading + facing + half);
    c.e2y = sin(heading + facing + half);
    c.cos_half = cos(half);
    c.range = 0.01 + neatm_rng_uniform(rng);
    return c;
}

START_TEST(the_filter_keeps_everything_a_cone_sees)
{
    neatm_rng rng = neatm_rng_seeded(21);
    double r = 0.002;
    int kept = 0;
    for (int t = 0; t < 2000; t++) {
        scene sc;
        scratch s;
        random_scene(&sc, &rng, r);
        scratch_init(&s, &sc);
        sim_gather_portable(&s.seen, sc.nr + sc.nb, sc.x[0], sc.y[0], r, 0);
        cone c = random_cone(&sc, &rng, r);
        int m = sim_filter_portable(&s.seen, &c, c.range, s.passed);
        char in[MAX * 2] = {0};
        int counted = 0;
        for (int j = 0; j < sim_padded(s.seen.n); j++) {
            in[j] = (char)(s.passed[j / 64] >> (j % 64) & 1);
            counted += in[j];
        }
        ck_assert_int_eq(counted, m);
        for (int j = s.seen.n; j < sim_padded(s.seen.n); j++)
            ck_assert(!in[j]); /* the padding */
        for (int j = 1; j < s.seen.n; j++) {
            double d = sc.half[j] < 0.0 ? cone_to_disc(&c, sc.x[j], sc.y[j], r)
                                        : cone_to_square(&c, sc.x[j], sc.y[j], sc.half[j]);
            if (d <= c.range)
                ck_assert_msg(in[j], "scene %d: candidate %d at %g dropped", t, j, d);
            kept += d <= c.range;
        }
        ck_assert(!in[0]); /* the robot itself */
    }
    ck_assert_int_gt(kept, 1000);
}
END_TEST

START_TEST(the_avx2_kernels_write_what_the_portable_ones_write)
{
#ifdef NEATM_HAVE_AVX2
    if (!__builtin_cpu_supports("avx2"))
        return;
    neatm_rng rng = neatm_rng_seeded(2121);
    double r = 0.002;
    for (int t = 0; t < 2000; t++) {
        scene sc;
        scratch a, b;
        random_scene(&sc, &rng, r);
        scratch_init(&a, &sc);
        scratch_init(&b, &sc);
        int self = t % 3 ? 0 : -1;
        double na = sim_gather_portable(&a.seen, sc.nr + sc.nb, sc.x[0], sc.y[0], r, self);
        double nb = sim_gather_avx2(&b.seen, sc.nr + sc.nb, sc.x[0], sc.y[0], r, self);
        ck_assert(na == nb);
        ck_assert_int_eq(a.seen.n, b.seen.n);
        size_t bytes = (size_t)sim_padded(a.seen.n) * sizeof(double);
        ck_assert(!memcmp(a.bound, b.bound, bytes));
        double top = 0.05 + neatm_rng_uniform(&rng), per_bin = SIM_SORT_BINS / top;
        sim_bins_portable(&a.seen, top, per_bin);
        sim_bins_avx2(&b.seen, top, per_bin);
        ck_assert(!memcmp(a.bin, b.bin, (size_t)sim_padded(a.seen.n) * sizeof(int)));
        cone c = random_cone(&sc, &rng, r);
        double limit = t % 2 ? c.range : 0.5 * c.range;
        int ma = sim_filter_portable(&a.seen, &c, limit, a.passed);
        int mb = sim_filter_avx2(&a.seen, &c, limit, b.passed);
        ck_assert_int_eq(ma, mb);
        ck_assert(!memcmp(a.passed, b.passed, (size_t)sim_words(a.seen.n) * sizeof(uint64_t)));
    }
#endif
}
END_TEST

int main(void)
{
    Suite *s = suite_create("kernels");
    TCase *tc = tcase_create("kernels");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, the_filter_keeps_everything_a_cone_sees);
    tcase_add_test(tc, the_avx2_kernels_write_what_the_portable_ones_write);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
