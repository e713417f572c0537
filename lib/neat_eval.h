/* Evaluation as jobs: a generation's (genome, trial) pairs are independent jobs, each writing
 * its own result slot, run by a backend. Results are combined in job order afterwards, so no
 * backend and no thread count changes a bit. Adding a backend (MPI, say) is its file and its
 * line in the table of lib/neat_eval_backends.c. */
#ifndef NEATM_NEAT_EVAL_H
#define NEATM_NEAT_EVAL_H

#include "neatm/neat.h"

/* n_jobs jobs; run_job(ctx, k) does job k, from any thread, touching only its own slot. */
typedef struct eval_jobs {
    int n_jobs;
    void (*run_job)(void *ctx, int job);
    void *ctx;
} eval_jobs;

typedef struct eval_backend {
    const char *name;
    /* Whether it can run with this many threads (0: as many as it likes). */
    int (*accepts)(int threads);
    void (*run)(const eval_jobs *jobs, int threads);
} eval_backend;

/* The backends, in the order they are asked: the first that accepts the thread count runs. */
extern const eval_backend *const eval_backends[];
extern const int eval_n_backends;
const eval_backend *eval_backend_for(int threads);

extern const eval_backend eval_serial;
extern const eval_backend eval_openmp;

#endif
