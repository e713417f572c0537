/* The OpenMP backend: the jobs shared out dynamically (their costs differ) among the
 * population's own number of threads, never the process-wide setting. */
#include "neat_eval.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* With threads 0 (every core: the backend's choice), a generation whose jobs take less than
 * this in all, judged by its first job, runs serially. Starting threads costs little, but on
 * a busy machine a generation ends only when its last thread has been scheduled, and idle
 * threads spin on a core before they sleep: a generation of XOR (150 jobs of microseconds)
 * took 50 times as long on two threads as on one. Explicit thread counts are obeyed. */
#define SERIAL_BELOW_SECONDS 0.01

static int openmp_accepts(int threads)
{
#ifdef _OPENMP
    return threads != 1;
#else
    (void)threads;
    return 0; /* built without OpenMP: the serial backend, the same results */
#endif
}

static void run_serially(const eval_jobs *jobs, int from)
{
    for (int k = from; k < jobs->n_jobs; k++)
        jobs->run_job(jobs->ctx, k);
}

static void openmp_run(const eval_jobs *jobs, int threads)
{
#ifdef _OPENMP
    int n = threads > 0 ? threads : omp_get_max_threads(), first = 0;
    if (threads == 0 && jobs->n_jobs > 1) {
        double t0 = omp_get_wtime();
        jobs->run_job(jobs->ctx, 0);
        first = 1;
        if ((omp_get_wtime() - t0) * jobs->n_jobs < SERIAL_BELOW_SECONDS)
            n = 1;
    }
    /* No more threads than jobs: a thread without one would only wait. */
    if (n > jobs->n_jobs - first)
        n = jobs->n_jobs - first;
    if (n <= 1) {
        run_serially(jobs, first);
        return;
    }
#pragma omp parallel for num_threads(n) schedule(dynamic, 1)
    for (int k = first; k < jobs->n_jobs; k++)
        jobs->run_job(jobs->ctx, k);
#else
    (void)threads;
    run_serially(jobs, 0);
#endif
}

const eval_backend eval_openmp = {"openmp", openmp_accepts, openmp_run};
