/* How many threads a generation's evaluation starts: no more than it has jobs for, and with
 * threads 0 (every core) none for a generation too small to gain from them. Which threads
 * run never changes a result (tests/test_golden.c). */
#include "helpers.h"
#include "neat_eval.h"

#include <omp.h>
#include <string.h>
#include <time.h>

#define MAX_JOBS 200

typedef struct recorder {
    int team[MAX_JOBS];          /* the size of the team that ran job k (1: serially) */
    int sleep_ms;                /* each job's work */
} recorder;

static void record_job(void *ctx, int k)
{
    recorder *r = ctx;
    r->team[k] = omp_in_parallel() ? omp_get_num_threads() : 1;
    if (r->sleep_ms) {
        struct timespec ts = {0, r->sleep_ms * 1000000L};
        nanosleep(&ts, NULL);
    }
}

/* The largest team any of n jobs ran in. */
static int largest_team(int n, int threads, int sleep_ms)
{
    recorder r;
    memset(&r, 0, sizeof r);
    r.sleep_ms = sleep_ms;
    eval_jobs jobs;
    memset(&jobs, 0, sizeof jobs); /* no result slots: nothing to exchange without MPI */
    jobs.n_jobs = n;
    jobs.run_job = record_job;
    jobs.ctx = &r;
    eval_backend_for(threads)->run(&jobs, threads);
    int most = 0;
    for (int k = 0; k < n; k++) {
        ck_assert_int_ge(r.team[k], 1); /* every job ran */
        most = r.team[k] > most ? r.team[k] : most;
    }
    return most;
}

START_TEST(no_more_threads_than_jobs)
{
    ck_assert_int_eq(largest_team(3, 8, 0), 3);
    ck_assert_int_eq(largest_team(1, 8, 0), 1);
    ck_assert_int_eq(largest_team(MAX_JOBS, 4, 0), 4); /* an explicit count is obeyed */
}
END_TEST

START_TEST(every_core_runs_a_tiny_generation_serially)
{
    /* 150 jobs of nothing, as XOR's generations nearly are. */
    ck_assert_int_eq(largest_team(150, 0, 0), 1);
}
END_TEST

START_TEST(every_core_shares_out_a_large_generation)
{
    /* 8 jobs of at least 3 ms: 24 ms of work, worth every core. */
    int cores = omp_get_max_threads();
    ck_assert_int_eq(largest_team(8, 0, 3), cores < 7 ? cores : 7); /* job 0 measured first */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("eval_threads");
    TCase *tc = tcase_create("eval_threads");
    tcase_add_test(tc, no_more_threads_than_jobs);
    tcase_add_test(tc, every_core_runs_a_tiny_generation_serially);
    tcase_add_test(tc, every_core_shares_out_a_large_generation);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
