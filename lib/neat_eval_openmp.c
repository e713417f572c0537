/* The OpenMP backend: the jobs shared out dynamically (their costs differ) among the
 * population's own number of threads, never the process-wide setting. */
#include "neat_eval.h"

#ifdef _OPENMP
#include <omp.h>
#endif

static int openmp_accepts(int threads)
{
#ifdef _OPENMP
    return threads != 1;
#else
    (void)threads;
    return 0; /* built without OpenMP: the serial backend, the same results */
#endif
}

static void openmp_run(const eval_jobs *jobs, int threads)
{
#ifdef _OPENMP
    int n = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for num_threads(n) schedule(dynamic, 1)
    for (int k = 0; k < jobs->n_jobs; k++)
        jobs->run_job(jobs->ctx, k);
#else
    (void)threads;
    for (int k = 0; k < jobs->n_jobs; k++)
        jobs->run_job(jobs->ctx, k);
#endif
}

const eval_backend eval_openmp = {"openmp", openmp_accepts, openmp_run};
