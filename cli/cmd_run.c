/* neatm run: a spec's experiment, with progress, Ctrl-C and --resume. */
#include "cli.h"
#include "progress.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage_run[] =
    "usage: neatm run SPEC [options]\n"
    "\n"
    "Runs every method of SPEC, `runs` times each, and writes to the results folder:\n"
    "  DIR/spec.resolved.yaml             the exact spec used, with seed, version, threads\n"
    "  DIR/summary.json                   one record per (method, run), and aggregates\n"
    "  DIR/METHOD/run-NN/generations.csv  one row per generation\n"
    "  DIR/METHOD/run-NN/champion.genome  the best genome of the run (with team.roles above 1,\n"
    "                                     the best team: one genome per role)\n"
    "  DIR/METHOD/run-NN/run.txt          the run's record, written when it finishes, with the\n"
    "                                     checksums of the two files above and its own\n"
    "  DIR/METHOD/run-NN/checkpoint       its state, until it finishes: after every generation,\n"
    "                                     or as spec keys checkpoint_generations and\n"
    "                                     checkpoint_seconds say, and when stopped\n"
    "Every file is written under a temporary name (.NAME.neatm-tmp.HOST.PID.N) and renamed, so\n"
    "none is ever half-written. The folder is locked (DIR/.neatm-lock): a second run into it\n"
    "is refused; --only runs share it and each locks its own run folder. A write that fails\n"
    "stops the run at once, naming the file and the reason.\n"
    "\n"
    "options:\n"
    "  --runs N           runs per method (spec key `runs`)\n"
    "  --generations N    generations per run (spec key `generations`)\n"
    "  --seed N           master seed (spec key `seed`); same seed, same results\n"
    "  --threads N        OpenMP threads, 0 for all cores (a tiny generation runs on one);\n"
    "                     results do not depend on it\n"
    "  --out DIR          results folder (default results/<spec name>)\n"
    "  --set KEY=VALUE    set any spec key, e.g. --set neat.population=200\n"
    "  --quiet            no progress on stderr\n"
    "  --resume           go on from each unfinished run's checkpoint, skip finished runs\n"
    "                     (refused if the spec changed beyond runs, generations, threads, or\n"
    "                     a run folder is another spec's or corrupted)\n"
    "  --force            start over: delete the results already in the folder (with --only,\n"
    "                     in that run's folder) first. Without --resume or --force, a folder\n"
    "                     that holds results is refused (exit 2) and nothing is written\n"
    "  --only METHOD:RUN  run only that run (e.g. neatm:3), for spreading a spec's runs over\n"
    "                     machines into one folder; then `neatm summarize DIR` writes the\n"
    "                     summary of every finished run\n"
    "  --mpi              under `mpirun -np N`: each generation's evaluations spread over the\n"
    "                     N processes (each with --threads threads), the same results as one\n"
    "                     process; rank 0 writes the folder and reports progress\n"
    "\n"
    "Progress goes to stderr: on a terminal a live line (run, generation, best, mean, time\n"
    "left); otherwise, for logs, a line per generation (best so far, mean, species, hidden\n"
    "nodes of the best and their mean, the best's sensors, seconds per generation, time\n"
    "left) and one per finished run; at the end a table of each method's runs.\n"
    "Ctrl-C stops after the current generation with a valid checkpoint (after the current\n"
    "run if that was its last generation; exit 130); a second Ctrl-C exits at once, leaving\n"
    "the last one. --resume goes on, bit for bit.\n"
    "exit status: 0 done, 1 could not write results, 2 bad spec, usage, checkpoint or run\n"
    "folder, 3 the folder is in use by another neatm, 130 interrupted\n";

static volatile sig_atomic_t stop_requested = 0;

static void on_signal(int sig)
{
    (void)sig;
    if (stop_requested)
        _exit(130); /* second Ctrl-C: every file on disk is already complete */
    stop_requested = 1;
}

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

/* --only METHOD:RUN, checked against the spec. */
static int parse_only(const char *text, const neatm_spec *spec, char *method, size_t size,
                      int *run)
{
    char name[32], tail;
    if (sscanf(text, "%31[^:]:%d%c", name, run, &tail) != 2 || *run < 0 || *run >= spec->runs) {
        fprintf(stderr, "neatm run: --only expects METHOD:RUN with RUN from 0 to %d, got '%s'\n",
                spec->runs - 1, text);
        return -1;
    }
    for (int m = 0; m < spec->n_methods; m++) {
        if (!strcmp(name, neatm_method_name(spec->methods[m]))) {
            snprintf(method, size, "%s", name);
            return 0;
        }
    }
    fprintf(stderr, "neatm run: --only: the spec has no method '%s'\n", name);
    return -1;
}

/* The fewest evaluations a generation of the spec has (population x trials, over its
 * methods): more MPI ranks than that would have nothing to do. */
static int fewest_jobs(const neatm_spec *spec)
{
    int fewest = 0;
    for (int m = 0; m < spec->n_methods; m++) {
        neatm_neat_def def = neatm_experiment_def(spec, spec->methods[m]);
        int jobs = def.population * (def.trials > 0 ? def.trials : 1);
        if (m == 0 || jobs < fewest)
            fewest = jobs;
    }
    return fewest;
}

/* The library prints nothing: why every rank is about to end comes here. */
static void say_why_mpi_aborts(void *ctx, const neatm_status *why)
{
    (void)ctx;
    fprintf(stderr, "neatm: ");
    neatm_status_print(why, stderr);
}

/* --mpi: MPI started, and the options of this rank (rank 0 writes and reports, the others
 * mirror it quietly). Returns 0, or the exit status having said why (on rank 0 only). */
static int start_mpi(int argc, char **argv, const neatm_spec *spec, neatm_run_options *opt,
                     int *rank)
{
    neatm_mpi_info mpi;
    neatm_status status = {0};
    neatm_mpi_set_abort(say_why_mpi_aborts, NULL);
    if (neatm_mpi_start(argc, argv, &stop_requested, &mpi, &status)) {
        if (mpi.rank == 0)
            cli_complain("run: --mpi", &status);
        return neatm_mpi_finish(EXIT_USAGE); /* after rank 0 has said why */
    }
    *rank = mpi.rank;
    int jobs = fewest_jobs(spec);
    if (mpi.size > jobs) {
        if (mpi.rank == 0)
            fprintf(stderr, "neatm run: --mpi: %d MPI ranks for a generation of %d evaluations "
                            "(population x trials): at most %d ranks\n", mpi.size, jobs, jobs);
        return neatm_mpi_finish(EXIT_USAGE);
    }
    opt->stop = mpi.stop;
    opt->mirror = mpi.rank != 0;
    if (opt->mirror)
        opt->progress = NULL;
    return 0;
}

static void report_run(int rc, progress_display *display, const neatm_run_options *opt,
                       const neatm_status *status, int quiet);

static int run_run(int argc, char **argv)
{
    cli_args a = {0};
    const char *out_dir = NULL, *only = NULL;
    int quiet = 0, resume = 0, force = 0, mpi = 0, rank = 0;
    const cli_option options[] = {
        {"--runs", CLI_KEY, "a value", NULL, "runs", 0, 0},
        {"--generations", CLI_KEY, "a value", NULL, "generations", 0, 0},
        {"--seed", CLI_KEY, "a value", NULL, "seed", 0, 0},
        {"--threads", CLI_KEY, "a value", NULL, "threads", 0, 0},
        {"--set", CLI_SET, "KEY=VALUE", NULL, NULL, 0, 0},
        {"--out", CLI_TEXT, "a folder", &out_dir, NULL, 0, 0},
        {"--only", CLI_TEXT, "METHOD:RUN", &only, NULL, 0, 0},
        {"--resume", CLI_FLAG, NULL, &resume, NULL, 0, 0},
        {"--force", CLI_FLAG, NULL, &force, NULL, 0, 0},
        {"--quiet", CLI_FLAG, NULL, &quiet, NULL, 0, 0},
        {"--mpi", CLI_FLAG, NULL, &mpi, NULL, 0, 0},
    };
    neatm_spec spec;
    int rc = cli_parse("run", usage_run, options, (int)(sizeof options / sizeof options[0]),
                       "SPEC", 1, 1, argc, argv, &a);
    if (rc < 0 && resume && force)
        rc = usage_error("run", "%s", "--resume goes on, --force starts over: not both");
    if (rc >= 0 || load_spec(a.positional[0], &a, &spec)) {
        cli_free(&a);
        return rc >= 0 ? rc : EXIT_USAGE;
    }
    cli_free(&a);
    char default_out[512];
    snprintf(default_out, sizeof default_out, "results/%s", spec.name);
    progress_display display = progress_display_for(stderr, isatty(STDERR_FILENO));
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = out_dir ? out_dir : default_out;
    opt.progress = quiet ? NULL : progress_show;
    opt.progress_ctx = &display;
    opt.stop = &stop_requested;
    char only_method[32];
    if (only) {
        if (parse_only(only, &spec, only_method, sizeof only_method, &opt.only_run))
            return EXIT_USAGE;
        opt.only_method = only_method;
    }
    neatm_status status = {0};
    opt.resume = resume;
    opt.force = force;
    opt.status = &status;
    if (mpi && (rc = start_mpi(argc, argv, &spec, &opt, &rank)) != 0)
        return rc;
    install_signals();
    rc = neatm_experiment_run(&spec, &opt);
    /* Rank 0 says how it went before MPI ends: once a rank exits with a failure, mpirun may
     * kill the others, rank 0 among them, before it has printed. */
    if (rank == 0)
        report_run(rc, &display, &opt, &status, quiet);
    int exit_status = cli_exit_of_status(rc);
    return mpi ? neatm_mpi_finish(exit_status) : exit_status; /* rank 0's on every rank */
}

static void report_run(int rc, progress_display *display, const neatm_run_options *opt,
                       const neatm_status *status, int quiet)
{
    progress_finish(display);
    if (rc == NEATM_STATUS_INTERRUPTED)
        fprintf(stderr, "neatm run: interrupted; checkpoints are in %s: the same command "
                        "with --resume goes on from there\n", opt->out_dir);
    else if (rc != NEATM_STATUS_OK && status->message[0])
        cli_complain("run", status);
    else if (rc != NEATM_STATUS_OK)
        fprintf(stderr, "neatm run: could not write results to %s\n", opt->out_dir);
    else if (!quiet)
        fprintf(stderr, "results in %s\n", opt->out_dir);
}

const cli_command cmd_run = {"run", usage_run, run_run};
