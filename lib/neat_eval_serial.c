/* The serial backend: every job in order on the calling thread. */
#include "neat_eval.h"

static int serial_accepts(int threads)
{
    return threads == 1;
}

static void serial_run(const eval_jobs *jobs, int threads)
{
    (void)threads;
    for (int k = 0; k < jobs->n_jobs; k++)
        jobs->run_job(jobs->ctx, k);
}

const eval_backend eval_serial = {"serial", serial_accepts, serial_run};
