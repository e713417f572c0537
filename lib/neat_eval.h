/* Evaluation as jobs: a generation's (genome, trial) pairs are independent jobs, each writing
 * its own result slot, run by a backend. Results are combined in job order afterwards, so no
 * backend and no thread count changes a bit. Adding a backend is its file and its line in the
 * table of lib/neat_eval_backends.c (MPI's: lib/neat_eval_mpi.c). */
#ifndef NEATM_NEAT_EVAL_H
#define NEATM_NEAT_EVAL_H

#include "neatm/neat.h"

#include <stddef.h>

/* Where the jobs' results live: job k's are the size bytes at base + k * size. */
typedef struct eval_slots {
    void *base;
    size_t size;
} eval_slots;

#define EVAL_MAX_SLOTS 4

/* n_jobs jobs; run_job(ctx, k) does job k, from any thread, touching only its own slot of
 * each of slots. The slots must hold all that a job writes: a backend of several processes
 * (MPI) moves those bytes alone, and refuses jobs that name none. */
typedef struct eval_jobs {
    int n_jobs;
    void (*run_job)(void *ctx, int job);
    void *ctx;
    int n_slots;
    eval_slots slots[EVAL_MAX_SLOTS];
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
/* The first backend after b in the table that accepts: what b runs its own share with. */
const eval_backend *eval_backend_after(const eval_backend *b, int threads);

/* MPI (lib/neat_eval_mpi.c) first: it accepts any thread count once neatm_mpi_start has run. */
extern const eval_backend eval_mpi;
extern const eval_backend eval_serial;
extern const eval_backend eval_openmp;

#endif
