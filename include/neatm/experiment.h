/* Running a spec: every method, `runs` times each, with the files of docs/model.md section 8
 * (The experiment). */
#ifndef NEATM_EXPERIMENT_H
#define NEATM_EXPERIMENT_H

#include "neatm/export.h"
#include "neatm/status.h"

#include "neatm/gathering.h"
#include "neatm/spec.h"

#include <signal.h>

/* One species of one generation: a row of a run folder's species.csv. */
typedef struct neatm_species_stats {
    int role;                    /* its population: 0, or a heterogeneous team's role */
    int id;                      /* the species' id, the same in every generation it lives */
    int size;                    /* members */
    double min_fitness, mean_fitness, max_fitness;
} neatm_species_stats;

/* Where a running experiment is, for a progress display. */
typedef struct neatm_progress {
    const char *method;
    int run, runs;               /* run index within the method, and runs per method */
    int job, jobs;               /* (method, run) pairs done so far, and in all */
    int generation, generations; /* generation just finished (0-based), and the cap */
    double best_fitness;         /* best of the run so far */
    int solved;                  /* the run has found a solution */
    int run_finished;            /* this report closes the run */
    double elapsed_seconds;      /* since the experiment started */
    /* The generation just finished, as its row of generations.csv has it. */
    double mean_fitness;
    int species;
    int best_hidden;             /* hidden nodes of its best genome */
    double mean_hidden;
    int best_sensors;            /* cone sensors of its best genome; -1 for a task without body */
    double generation_seconds;   /* its evaluation and reproduction */
    /* Its spread of fitness over every genome (of every role), and its species, which are
     * species_stats[0 .. n_species_stats - 1], valid during the call. */
    double min_fitness, median_fitness, max_fitness;
    int n_species_stats;
    const neatm_species_stats *species_stats;
} neatm_progress;

typedef void (*neatm_progress_fn)(void *ctx, const neatm_progress *progress);

typedef struct neatm_run_options {
    const char *out_dir;                 /* results folder */
    neatm_progress_fn progress;          /* called after every generation; may be NULL */
    void *progress_ctx;
    volatile sig_atomic_t *stop;         /* when it becomes non-zero, stop at a safe point */
    const char *only_method;             /* if set, run only (only_method, only_run) */
    int only_run;
    int resume;                          /* go on from checkpoints; skip finished runs */
    neatm_status *status;                /* receives why a run is refused; may be NULL */
    /* Without resume, a folder (with only_method: a run folder) that already holds results
     * is refused (NEATM_STATUS_INVALID); with force they are deleted first. */
    int force;
    /* Another process writes these results (MPI: every rank but 0 runs the same experiment
     * alongside): read what a resume needs, write nothing, take no lock. */
    int mirror;
} neatm_run_options;

/* Run the experiment and write DIR/spec.resolved.yaml, DIR/summary.json (not with
 * only_method: `neatm summarize` writes it then) and, per run,
 * DIR/METHOD/run-NN/{generations.csv,champion.genome,run.txt}, every file through a temporary
 * name. The folder is locked (DIR/.neatm-lock; with only_method, shared, and the run
 * folder's alone). Every checkpoint and run.txt carries the spec's fingerprint and a resume
 * refuses a foreign or corrupted one. Interrupted (also between runs), it writes what the
 * finished runs produced and returns NEATM_STATUS_INTERRUPTED. Returns a neatm_status_code:
 * NEATM_STATUS_OK, or why it stopped, in options->status too (IO: a write failed; INVALID:
 * a checkpoint or results folder cannot be resumed; BUSY: another neatm writes the folder). */
NEATM_API int neatm_experiment_run(const neatm_spec *spec, const neatm_run_options *options);

/* Rebuild DIR/summary.json from the finished run folders under DIR: those whose run.txt and
 * files verify and carry this spec's fingerprint. A run folder left out for another reason
 * than being unfinished (another spec's, corrupted) gets a line in warnings, if not NULL.
 * Returns 0, or -1 if summary.json cannot be written, with why in status (NEATM_STATUS_IO)
 * and errno. */
NEATM_API int neatm_experiment_summarize(const neatm_spec *spec, const char *dir, int threads,
                                         FILE *warnings, neatm_status *status);

/* DIR/spec.resolved.yaml, the spec a results folder was made with, under the name of the spec
 * it was resolved from. Returns 0, or -1 with the errors in diag. */
NEATM_API int neatm_experiment_spec(const char *dir, neatm_spec *spec, neatm_diag *diag);

/* The run seed and best generation a run.txt records, its checksum verified. Returns 0, 1 if
 * there is no such file, or -1 with the reason in status
 * (the file named in its place). */
NEATM_API int neatm_run_origin(const char *run_txt, uint64_t *seed, int *best_generation,
                               neatm_status *status);

/* The NEAT definition a spec gives one method: the task's inputs, outputs and whatever its
 * configure hook adds (for gathering: the epochs and the body, evolved for neatm, the fixed
 * Khepera one for neat). */
NEATM_API neatm_neat_def neatm_experiment_def(const neatm_spec *spec, neatm_method method);

/* The seed of run `run` (0-based) of a method of the spec: what the run's population is
 * created with and run.txt records. 0 for a NULL spec. */
NEATM_API uint64_t neatm_experiment_run_seed(const neatm_spec *spec, neatm_method method,
                                             int run);

/* What every checkpoint and run.txt carries to tell a spec's runs: FNV-1a of the spec as
 * neatm_spec_write puts it, without the keys a resume may change (runs, generations, threads,
 * checkpoint_generations, checkpoint_seconds). */
NEATM_API uint64_t neatm_spec_fingerprint(const neatm_spec *spec);

/* The thread count a spec resolves to (threads: 0 means every core). */
NEATM_API int neatm_spec_threads(const neatm_spec *spec);

#endif
