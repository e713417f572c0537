/* One run's generations spread over the ranks of mpirun (`neatm run SPEC --mpi`). Every rank
 * runs the same experiment from the same spec and seed; each evaluates its share of every
 * generation and the results are exchanged, so every rank breeds the same population and the
 * results are those of one process, bit for bit, for any number of ranks. Rank 0 writes the
 * results folder; the others run with neatm_run_options.mirror set and write nothing. */
#ifndef NEATM_MPI_H
#define NEATM_MPI_H

#include "neatm/export.h"
#include "neatm/status.h"

#include <signal.h>
#include <stddef.h>

typedef struct neatm_mpi_info {
    int rank, size;
    /* The stop every rank agrees on: neatm_run_options.stop on each. It follows the stop
     * flags given to neatm_mpi_start (a signal to any rank) at each generation's exchange. */
    volatile sig_atomic_t *stop;
} neatm_mpi_info;

/* Start MPI for this process, started by mpirun (or another MPI launcher) with the same
 * arguments on every rank (argv, compared across ranks); stop is this rank's own stop flag
 * (its signal handler's). From here on, populations evaluate through the ranks. Returns 0,
 * or -1 with the reason in status: this build has no MPI (NEATM_STATUS_UNSUPPORTED), not
 * started by a launcher, the ranks' arguments differ (MPI is finished again then). */
NEATM_API int neatm_mpi_start(int argc, char **argv, volatile sig_atomic_t *stop,
                              neatm_mpi_info *info, neatm_status *status);

/* Called on a rank, with why, when the run cannot go on on any rank (a rank ended before rank
 * 0, jobs without result slots), just before MPI_Abort ends every rank: the library prints
 * nothing itself, so this is where a caller says why. NULL: no hook. */
typedef void (*neatm_mpi_abort_fn)(void *ctx, const neatm_status *why);
NEATM_API void neatm_mpi_set_abort(neatm_mpi_abort_fn fn, void *ctx);

/* Every rank, at its end, with its own exit status: returns rank 0's (the one to exit with;
 * a rank still evaluating when rank 0 ends learns it at its next exchange and stops) and
 * finishes MPI. Without neatm_mpi_start: returns status. */
NEATM_API int neatm_mpi_finish(int status);

#endif
