/* The MPI backend: one run's generations spread over the ranks of mpirun. Every rank runs the
 * same experiment from the same spec and seed, so every rank holds the same population: job k
 * of a generation is evaluated on rank k % size (on that rank's threads), and the results are
 * exchanged (MPI_Allgatherv) so that every rank has all of them in job order and breeds the
 * same next generation. No genome is ever sent, and the results are one process's, bit for bit.
 *
 * Each generation's exchange starts with a word from every rank (MPI_Allreduce): a stop asked
 * for on any rank, so all stop after the same generation; and whether rank 0 has ended (a
 * failed write, a refused resume), so no rank waits for it forever. neatm_mpi_finish sends the
 * same word, which is how a rank still evaluating learns that rank 0 has ended.
 *
 * MPI is process-wide, and so is this state; only the main thread calls MPI (the threads of a
 * rank's share never do), one population at a time, in the same order on every rank. */
#include "neat_eval.h"
#include "neatm/mpi.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef NEATM_HAVE_MPI
#include <mpi.h>

static struct {
    int active, rank, size;
    volatile sig_atomic_t *own_stop;  /* this rank's signal handler's */
    volatile sig_atomic_t agreed_stop; /* what every rank's runner reads */
    int rank0_ended;                   /* no exchange is left to take part in */
    int rank0_status;
    int failed_start;                  /* started, refused: finish only waits and ends MPI */
} mpi;

/* The word: the maximum over the ranks of each. */
enum { WORD_STOP, WORD_RANK0_ENDED, WORD_OTHER_ENDED, WORD_SIZE };

static void exchange_word(int ending, int status, int word[WORD_SIZE])
{
    int mine[WORD_SIZE] = {0};
    mine[WORD_STOP] = mpi.own_stop && *mpi.own_stop;
    mine[WORD_RANK0_ENDED] = ending && mpi.rank == 0 ? status + 1 : 0;
    mine[WORD_OTHER_ENDED] = ending && mpi.rank != 0;
    MPI_Allreduce(mine, word, WORD_SIZE, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (word[WORD_RANK0_ENDED]) {
        mpi.rank0_ended = 1;
        mpi.rank0_status = word[WORD_RANK0_ENDED] - 1;
    }
}

static int accepts(int threads)
{
    (void)threads;
    return mpi.active;
}

/* How many of n_jobs jobs rank r evaluates: r, r + size, r + 2 size, ... */
static int share_of(int n_jobs, int r)
{
    return n_jobs > r ? (n_jobs - r - 1) / mpi.size + 1 : 0;
}

static void run_share_job(void *ctx, int i)
{
    const eval_jobs *jobs = ctx;
    jobs->run_job(jobs->ctx, mpi.rank + i * mpi.size);
}

static size_t job_bytes(const eval_jobs *jobs)
{
    size_t n = 0;
    for (int s = 0; s < jobs->n_slots; s++)
        n += jobs->slots[s].size;
    return n;
}

/* Job k's slots, one after the other, to or from buf. */
static void pack_job(const eval_jobs *jobs, int k, unsigned char *buf)
{
    for (int s = 0; s < jobs->n_slots; s++) {
        memcpy(buf, (unsigned char *)jobs->slots[s].base + (size_t)k * jobs->slots[s].size,
               jobs->slots[s].size);
        buf += jobs->slots[s].size;
    }
}

static void unpack_job(const eval_jobs *jobs, int k, const unsigned char *buf)
{
    for (int s = 0; s < jobs->n_slots; s++) {
        memcpy((unsigned char *)jobs->slots[s].base + (size_t)k * jobs->slots[s].size, buf,
               jobs->slots[s].size);
        buf += jobs->slots[s].size;
    }
}

/* Every rank's share to every rank, each result into its job's slot. */
static void gather_results(const eval_jobs *jobs)
{
    size_t bytes = job_bytes(jobs);
    int mine = share_of(jobs->n_jobs, mpi.rank);
    int *counts = neatm_xmalloc((size_t)mpi.size * sizeof *counts);
    int *first = neatm_xmalloc((size_t)mpi.size * sizeof *first);
    for (int r = 0, at = 0; r < mpi.size; r++) {
        counts[r] = share_of(jobs->n_jobs, r);
        first[r] = at;
        at += counts[r];
    }
    unsigned char *out = neatm_xmalloc((mine ? (size_t)mine : 1) * bytes);
    unsigned char *all = neatm_xmalloc((jobs->n_jobs ? (size_t)jobs->n_jobs : 1) * bytes);
    for (int i = 0; i < mine; i++)
        pack_job(jobs, mpi.rank + i * mpi.size, out + (size_t)i * bytes);
    MPI_Datatype job;
    MPI_Type_contiguous((int)bytes, MPI_BYTE, &job); /* counts in jobs: no int overflow */
    MPI_Type_commit(&job);
    MPI_Allgatherv(out, mine, job, all, counts, first, job, MPI_COMM_WORLD);
    MPI_Type_free(&job);
    for (int r = 0; r < mpi.size; r++)
        for (int i = 0; i < counts[r]; i++)
            unpack_job(jobs, r + i * mpi.size, all + (size_t)(first[r] + i) * bytes);
    free(all);
    free(out);
    free(first);
    free(counts);
}

/* Once rank 0 has ended, nobody is left to exchange with: zeros, and the runner stops (the
 * agreed stop is set), writing nothing. */
static void zero_results(const eval_jobs *jobs)
{
    for (int s = 0; s < jobs->n_slots; s++)
        memset(jobs->slots[s].base, 0, (size_t)jobs->n_jobs * jobs->slots[s].size);
    mpi.agreed_stop = 1;
}

static neatm_mpi_abort_fn abort_hook;
static void *abort_ctx;

void neatm_mpi_set_abort(neatm_mpi_abort_fn fn, void *ctx)
{
    abort_hook = fn;
    abort_ctx = ctx;
}

/* The run cannot go on on any rank: the caller's hook hears why (the library prints nothing),
 * then MPI_Abort ends every rank, since the others would wait for this one forever. */
static void abort_every_rank(const char *why)
{
    neatm_status status;
    neatm_status_set(&status, NEATM_STATUS_INTERNAL, "%s", why);
    if (abort_hook)
        abort_hook(abort_ctx, &status);
    MPI_Abort(MPI_COMM_WORLD, 1);
}

static void run(const eval_jobs *jobs, int threads)
{
    if (mpi.rank0_ended) {
        zero_results(jobs);
        return;
    }
    if (jobs->n_jobs > 0 && jobs->n_slots == 0) {
        /* A caller that did not say where its results are: the other ranks' would be lost. */
        abort_every_rank("a generation's jobs name no result slots: they cannot be spread "
                         "over MPI ranks");
    }
    eval_jobs share = {share_of(jobs->n_jobs, mpi.rank), run_share_job, (void *)jobs, 0, {{0}}};
    eval_backend_after(&eval_mpi, threads)->run(&share, threads);
    int word[WORD_SIZE];
    exchange_word(0, 0, word);
    if (word[WORD_OTHER_ENDED] && !word[WORD_RANK0_ENDED]) {
        /* A rank saw other files than rank 0 (a checkpoint changed under it): its results
         * would not be rank 0's, and rank 0 would wait for it forever. */
        if (mpi.rank == 0)
            abort_every_rank("an MPI rank ended before rank 0 (did the results folder change "
                             "under the run?); stopping every rank");
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (word[WORD_STOP])
        mpi.agreed_stop = 1;
    if (mpi.rank0_ended)
        zero_results(jobs);
    else
        gather_results(jobs);
}

/* FNV-1a of the arguments after the program's name, each with its terminating NUL. */
static uint64_t arguments_hash(int argc, char **argv)
{
    uint64_t h = NEATM_FNV_OFFSET;
    for (int i = 1; i < argc; i++)
        h = neatm_fnv1a(h, argv[i], strlen(argv[i]) + 1);
    return h;
}

/* Started by a launcher? Without one, MPI_Init makes a world of one (a "singleton"): a
 * forgotten mpirun, which would run everything on one process without a word. */
static int launched(void)
{
    static const char *const set_by_launchers[] = {
        "OMPI_COMM_WORLD_SIZE", /* Open MPI's mpirun */
        "PMI_SIZE",             /* MPICH's and Intel MPI's, srun --mpi=pmi2 */
        "PMIX_RANK",            /* srun --mpi=pmix, PRRTE */
    };
    for (size_t k = 0; k < sizeof set_by_launchers / sizeof set_by_launchers[0]; k++)
        if (getenv(set_by_launchers[k]))
            return 1;
    return 0;
}

int neatm_mpi_start(int argc, char **argv, volatile sig_atomic_t *stop, neatm_mpi_info *info,
                    neatm_status *status)
{
    memset(info, 0, sizeof *info);
    if (mpi.active)
        return neatm_error(status, "MPI is already started");
    if (!launched())
        return neatm_error(status, "not started by mpirun: run it as `mpirun -np N "
                           "neatm run SPEC --mpi` (N processes)");
    int provided;
    MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &info->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &info->size);
    /* Lockstep needs one program: the same arguments on every rank. */
    uint64_t h = arguments_hash(argc, argv), lo, hi;
    MPI_Allreduce(&h, &lo, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&h, &hi, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
    if (lo != hi) {
        /* MPI stays up until neatm_mpi_finish: rank 0 must say why before any rank exits, or
         * mpirun, seeing a rank end badly, kills rank 0 before it has. */
        mpi.failed_start = 1;
        return neatm_error(status, "the %d MPI ranks were not started with the same "
                           "arguments (one command line for all)", info->size);
    }
    mpi.active = 1;
    mpi.rank = info->rank;
    mpi.size = info->size;
    mpi.own_stop = stop;
    mpi.agreed_stop = 0;
    mpi.rank0_ended = 0;
    info->stop = &mpi.agreed_stop;
    return 0;
}

int neatm_mpi_finish(int status)
{
    if (mpi.failed_start) { /* every rank waits for the others (and rank 0's message) */
        mpi.failed_start = 0;
        MPI_Barrier(MPI_COMM_WORLD);
        MPI_Finalize();
        return status;
    }
    if (!mpi.active)
        return status;
    if (!mpi.rank0_ended) {
        int word[WORD_SIZE];
        exchange_word(1, status, word);
        if (!word[WORD_RANK0_ENDED]) /* rank 0 is evaluating: see run() */
            MPI_Abort(MPI_COMM_WORLD, 1);
    }
    mpi.active = 0;
    MPI_Finalize();
    return mpi.rank0_status;
}

#else /* built without MPI: --mpi is refused, saying so */
void neatm_mpi_set_abort(neatm_mpi_abort_fn fn, void *ctx)
{
    (void)fn;
    (void)ctx;
}

static int accepts(int threads)
{
    (void)threads;
    return 0;
}

static void run(const eval_jobs *jobs, int threads)
{
    (void)jobs;
    (void)threads;
}

int neatm_mpi_start(int argc, char **argv, volatile sig_atomic_t *stop, neatm_mpi_info *info,
                    neatm_status *status)
{
    (void)argc;
    (void)argv;
    (void)stop;
    memset(info, 0, sizeof *info);
    return neatm_status_set(status, NEATM_STATUS_UNSUPPORTED, "this neatm was built without "
                            "MPI (install an MPI, e.g. Debian's libopenmpi-dev, and build "
                            "again: meson setup -Dmpi=enabled)");
}

int neatm_mpi_finish(int status)
{
    return status;
}

#endif

const eval_backend eval_mpi = {"mpi", accepts, run};
