#include "helpers.h"

#include <math.h>

START_TEST(same_seed_same_stream)
{
    neatm_rng a = neatm_rng_seeded(7), b = neatm_rng_seeded(7), c = neatm_rng_seeded(8);
    int differs = 0;
    for (int i = 0; i < 100; i++) {
        uint64_t x = neatm_rng_next(&a);
        ck_assert_uint_eq(x, neatm_rng_next(&b));
        differs |= x != neatm_rng_next(&c);
    }
    ck_assert(differs);
}
END_TEST

START_TEST(derived_streams_depend_on_every_index)
{
    uint64_t base = neatm_seed_derive(1, 2, 3, 4);
    ck_assert_uint_eq(base, neatm_seed_derive(1, 2, 3, 4));
    ck_assert_uint_ne(base, neatm_seed_derive(2, 2, 3, 4));
    ck_assert_uint_ne(base, neatm_seed_derive(1, 3, 3, 4));
    ck_assert_uint_ne(base, neatm_seed_derive(1, 2, 4, 4));
    ck_assert_uint_ne(base, neatm_seed_derive(1, 2, 3, 5));
    /* Swapped indices must not collide either. */
    ck_assert_uint_ne(neatm_seed_derive(1, 2, 3, 0), neatm_seed_derive(1, 3, 2, 0));
}
END_TEST

START_TEST(below_stays_in_range_and_covers_it)
{
    neatm_rng r = neatm_rng_seeded(3);
    int seen[7] = {0};
    for (int i = 0; i < 7000; i++) {
        uint32_t k = neatm_rng_below(&r, 7);
        ck_assert_uint_lt(k, 7);
        seen[k]++;
    }
    for (int k = 0; k < 7; k++)
        ck_assert_int_gt(seen[k], 850); /* expected 1000 each */
}
END_TEST

START_TEST(distributions_have_their_moments)
{
    neatm_rng r = neatm_rng_seeded(11);
    const int n = 200000;
    double sum = 0, sq = 0, usum = 0;
    int cauchy_inside = 0;
    neatm_dist u = neatm_dist_make(NEATM_DIST_UNIFORM, -1, 3);
    for (int i = 0; i < n; i++) {
        double g = neatm_rng_gaussian(&r, 2.0, 0.5);
        sum += g;
        sq += (g - 2.0) * (g - 2.0);
        double x = neatm_dist_sample(&u, &r);
        ck_assert(x >= -1 && x < 3);
        usum += x;
        /* Half of a Cauchy(0, 5) lies within +-5. */
        cauchy_inside += fabs(neatm_rng_cauchy(&r, 0.0, 5.0)) < 5.0;
    }
    ck_assert_double_eq_tol(sum / n, 2.0, 0.01);
    ck_assert_double_eq_tol(sqrt(sq / n), 0.5, 0.01);
    ck_assert_double_eq_tol(usum / n, 1.0, 0.02);
    ck_assert_double_eq_tol((double)cauchy_inside / n, 0.5, 0.01);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rng");
    TCase *tc = tcase_create("rng");
    tcase_add_test(tc, same_seed_same_stream);
    tcase_add_test(tc, derived_streams_depend_on_every_index);
    tcase_add_test(tc, below_stays_in_range_and_covers_it);
    tcase_add_test(tc, distributions_have_their_moments);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
