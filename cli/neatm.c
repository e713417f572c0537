/* The neatm command: parses argv and calls the library. */
#include <neatm/neatm.h>

#include "bench.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define EXIT_USAGE 2

static const char usage_main[] =
    "usage: neatm COMMAND [ARGS]\n"
    "\n"
    "Evolve robot team controllers and sensor morphologies (NEAT, NEAT-M).\n"
    "\n"
    "commands:\n"
    "  run SPEC        run an experiment spec and write its results folder\n"
    "  validate SPEC   check a spec; errors as FILE:LINE:COL: message (exit 2)\n"
    "  show SPEC       print the resolved spec as YAML, every default filled in\n"
    "  bench           simulator and network throughput, as JSON\n"
    "  help [COMMAND]  this text, or a command's options\n"
    "\n"
    "options: --help, --version\n"
    "Every command reading a spec also takes --set KEY=VALUE (repeatable).\n";

static const char usage_run[] =
    "usage: neatm run SPEC [options]\n"
    "\n"
    "Runs every method of SPEC, `runs` times each, and writes to the results folder:\n"
    "  DIR/spec.resolved.yaml             the exact spec used, with seed, version, threads\n"
    "  DIR/summary.json                   one record per (method, run), and aggregates\n"
    "  DIR/METHOD/run-NN/generations.csv  one row per generation\n"
    "  DIR/METHOD/run-NN/champion.genome  the best genome of the run\n"
    "Every file is written under a temporary name and renamed, so none is ever half-written.\n"
    "\n"
    "options:\n"
    "  --runs N           runs per method (spec key `runs`)\n"
    "  --generations N    generations per run (spec key `generations`)\n"
    "  --seed N           master seed (spec key `seed`); same seed, same results\n"
    "  --threads N        OpenMP threads, 0 for all cores; results do not depend on it\n"
    "  --out DIR          results folder (default results/<spec name>)\n"
    "  --set KEY=VALUE    set any spec key, e.g. --set neat.population=200\n"
    "  --quiet            no progress on stderr\n"
    "\n"
    "Progress goes to stderr: a live line on a terminal, one line per run otherwise.\n"
    "Ctrl-C stops after the current generation, keeping the finished runs (exit 130).\n"
    "exit status: 0 done, 1 could not write results, 2 bad spec or usage, 130 interrupted\n";

static const char usage_validate[] =
    "usage: neatm validate SPEC [--set KEY=VALUE]...\n"
    "\n"
    "Checks SPEC and everything it includes. Prints every error as FILE:LINE:COL: message\n"
    "and exits 2 if there is any, else prints 'SPEC: ok' and exits 0.\n";

static const char usage_show[] =
    "usage: neatm show SPEC [--set KEY=VALUE]...\n"
    "\n"
    "Prints the resolved spec as YAML: includes merged, overrides applied, every default\n"
    "filled in. Saved to a file, the output validates and shows the same.\n";

static const char usage_bench[] =
    "usage: neatm bench [--steps N] [--threads N] [--seconds S]\n"
    "\n"
    "Prints JSON with robot_steps_per_second for teams stepping through whole lifetimes of\n"
    "N steps (default 10000), driven by one random network (the same for all cases):\n"
    "  env1_fixed    the paper's environment 1 (5 medium, 10 large blocks), 20 robots on the\n"
    "                fixed Khepera III-like morphology\n"
    "  env1_largest  the same with the largest NEAT-M body (10 sensors, range 1, FOV pi)\n"
    "  swarm_2000    2000 robots, 1500 blocks of environment 1's mix in a 10 x 10 arena\n"
    "each on one thread (lifetimes repeated for at least S seconds, default 1; 0 for one)\n"
    "and with"
    " every thread (--threads, default all cores) running the same lifetimes at once;\n"
    "and network_activations_per_second for the fixed morphology's start network.\n";

typedef struct cli_args {
    const char *spec_path;
    const char **overrides;
    int n_overrides;
    char **owned;         /* override strings built from --runs and friends */
    int n_owned;
    const char *out_dir;
    int quiet;
} cli_args;

static void add_override(cli_args *a, const char *text)
{
    a->overrides = realloc(a->overrides, (size_t)(a->n_overrides + 1) * sizeof(char *));
    if (!a->overrides) {
        perror("neatm");
        exit(1);
    }
    a->overrides[a->n_overrides++] = text;
}

static void add_keyed_override(cli_args *a, const char *key, const char *value)
{
    size_t n = strlen(key) + strlen(value) + 2;
    char *s = malloc(n);
    a->owned = realloc(a->owned, (size_t)(a->n_owned + 1) * sizeof(char *));
    if (!s || !a->owned) {
        perror("neatm");
        exit(1);
    }
    snprintf(s, n, "%s=%s", key, value);
    a->owned[a->n_owned++] = s;
    add_override(a, s);
}

static void free_args(cli_args *a)
{
    for (int i = 0; i < a->n_owned; i++)
        free(a->owned[i]);
    free(a->owned);
    free(a->overrides);
}

static int usage_error(const char *command, const char *fmt, const char *arg)
{
    fprintf(stderr, "neatm %s: ", command);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see 'neatm %s --help')\n", command);
    return EXIT_USAGE;
}

/* Parses the arguments after the command. run_flags: accept run's options too. Returns -1 to
 * go on, else an exit status. */
static int parse_args(const char *command, const char *usage, int run_flags, int argc,
                      char **argv, cli_args *a)
{
    static const char *const keyed[][2] = {
        {"--runs", "runs"}, {"--generations", "generations"}, {"--seed", "seed"},
        {"--threads", "threads"}};
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage, stdout);
            return 0;
        }
        if (!strcmp(arg, "--set")) {
            if (i + 1 >= argc)
                return usage_error(command, "%s needs KEY=VALUE", arg);
            add_override(a, argv[++i]);
            continue;
        }
        int matched = 0;
        for (size_t k = 0; run_flags && k < sizeof keyed / sizeof keyed[0]; k++) {
            if (strcmp(arg, keyed[k][0]) == 0) {
                if (i + 1 >= argc)
                    return usage_error(command, "%s needs a value", arg);
                add_keyed_override(a, keyed[k][1], argv[++i]);
                matched = 1;
            }
        }
        if (matched)
            continue;
        if (run_flags && !strcmp(arg, "--out")) {
            if (i + 1 >= argc)
                return usage_error(command, "%s needs a folder", arg);
            a->out_dir = argv[++i];
        } else if (run_flags && !strcmp(arg, "--quiet")) {
            a->quiet = 1;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            return usage_error(command, "unknown option '%s'", arg);
        } else if (!a->spec_path) {
            a->spec_path = arg;
        } else {
            return usage_error(command, "unexpected argument '%s'", arg);
        }
    }
    if (!a->spec_path)
        return usage_error(command, "%s", "missing SPEC");
    return -1;
}

static int load_spec(const cli_args *a, neatm_spec *spec)
{
    neatm_diag diag = {0, NULL};
    if (neatm_spec_load(a->spec_path, a->overrides, a->n_overrides, spec, &diag) == 0)
        return 0;
    neatm_diag_print(&diag, stderr);
    fprintf(stderr, "%d error%s in %s\n", diag.count, diag.count == 1 ? "" : "s", a->spec_path);
    neatm_diag_free(&diag);
    return -1;
}

static int cmd_validate(int argc, char **argv)
{
    cli_args a = {0};
    neatm_spec spec;
    int rc = parse_args("validate", usage_validate, 0, argc, argv, &a);
    if (rc < 0) {
        rc = load_spec(&a, &spec) ? EXIT_USAGE : 0;
        if (rc == 0)
            printf("%s: ok\n", a.spec_path);
    }
    free_args(&a);
    return rc;
}

static int cmd_show(int argc, char **argv)
{
    cli_args a = {0};
    neatm_spec spec;
    int rc = parse_args("show", usage_show, 0, argc, argv, &a);
    if (rc < 0) {
        rc = load_spec(&a, &spec) ? EXIT_USAGE : 0;
        if (rc == 0)
            neatm_spec_write(&spec, stdout);
    }
    free_args(&a);
    return rc;
}

static int parse_count(const char *flag, const char *text, long lo, long hi, long *out)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0' || v < lo || v > hi) {
        fprintf(stderr, "neatm bench: %s expects an integer from %ld to %ld, got '%s'\n", flag,
                lo, hi, text);
        return -1;
    }
    *out = v;
    return 0;
}

static int cmd_bench(int argc, char **argv)
{
    long steps = 10000, threads = 0, seconds = 1;
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage_bench, stdout);
            return 0;
        }
        long *slot = !strcmp(arg, "--steps")     ? &steps
                     : !strcmp(arg, "--threads") ? &threads
                     : !strcmp(arg, "--seconds") ? &seconds
                                                 : NULL;
        if (!slot)
            return usage_error("bench", "unknown option '%s'", arg);
        if (i + 1 >= argc)
            return usage_error("bench", "%s needs a value", arg);
        long hi = slot == &steps ? 100000000L : 4096L;
        if (parse_count(arg, argv[++i], slot == &steps ? 1 : 0, hi, slot))
            return EXIT_USAGE;
    }
    return bench_main((int)steps, (int)threads, (double)seconds, stdout);
}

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

typedef struct progress_display {
    int tty;
    int drew_line;
} progress_display;

static void format_duration(double s, char *buf, size_t size)
{
    long t = (long)(s + 0.5);
    if (t >= 3600)
        snprintf(buf, size, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else
        snprintf(buf, size, "%ld:%02ld", t / 60, t % 60);
}

static void show_progress(void *ctx, const neatm_progress *p)
{
    progress_display *d = ctx;
    if (d->tty) {
        /* Time left from the generations done so far against the most there can be. */
        double done = (double)p->job * p->generations + p->generation + 1;
        double total = (double)p->jobs * p->generations;
        char left[32];
        format_duration(p->elapsed_seconds / done * (total - done), left, sizeof left);
        int width = 20, filled = (int)(width * done / total);
        fprintf(stderr, "\r\033[K[%.*s%*s] %s run %d/%d  gen %d/%d  best %.4g%s  left <= %s",
                filled, "####################", width - filled, "", p->method, p->run + 1,
                p->runs, p->generation + 1, p->generations, p->best_fitness,
                p->solved ? "  solved" : "", left);
        d->drew_line = 1;
        if (p->job + 1 == p->jobs && p->run_finished) {
            fputc('\n', stderr);
            d->drew_line = 0;
        }
    } else if (p->run_finished) {
        char elapsed[32];
        format_duration(p->elapsed_seconds, elapsed, sizeof elapsed);
        fprintf(stderr, "%s run %d/%d: %d generations, best fitness %.6g%s (elapsed %s)\n",
                p->method, p->run + 1, p->runs, p->generation + 1, p->best_fitness,
                p->solved ? ", solved" : "", elapsed);
    }
    fflush(stderr);
}

static int cmd_run(int argc, char **argv)
{
    cli_args a = {0};
    neatm_spec spec;
    int rc = parse_args("run", usage_run, 1, argc, argv, &a);
    if (rc >= 0 || load_spec(&a, &spec)) {
        free_args(&a);
        return rc >= 0 ? rc : EXIT_USAGE;
    }
    char default_out[512];
    snprintf(default_out, sizeof default_out, "results/%s", spec.name);
    progress_display display = {isatty(STDERR_FILENO), 0};
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = a.out_dir ? a.out_dir : default_out;
    opt.progress = a.quiet ? NULL : show_progress;
    opt.progress_ctx = &display;
    opt.stop = &stop_requested;
    install_signals();
    rc = neatm_experiment_run(&spec, &opt);
    if (display.drew_line)
        fputc('\n', stderr);
    if (rc == NEATM_RUN_INTERRUPTED)
        fprintf(stderr, "neatm run: interrupted; finished runs are in %s\n", opt.out_dir);
    else if (rc != NEATM_RUN_OK)
        fprintf(stderr, "neatm run: could not write results to %s\n", opt.out_dir);
    else if (!a.quiet)
        fprintf(stderr, "results in %s\n", opt.out_dir);
    free_args(&a);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage_main, stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        fputs(usage_main, stdout);
        return 0;
    }
    if (!strcmp(cmd, "--version")) {
        printf("neatm %s\n", NEATM_VERSION);
        return 0;
    }
    if (!strcmp(cmd, "help")) {
        const char *topic = argc > 2 ? argv[2] : "";
        fputs(!strcmp(topic, "run")        ? usage_run
              : !strcmp(topic, "validate") ? usage_validate
              : !strcmp(topic, "show")     ? usage_show
              : !strcmp(topic, "bench")    ? usage_bench
                                           : usage_main,
              stdout);
        return 0;
    }
    if (!strcmp(cmd, "run"))
        return cmd_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "validate"))
        return cmd_validate(argc - 2, argv + 2);
    if (!strcmp(cmd, "show"))
        return cmd_show(argc - 2, argv + 2);
    if (!strcmp(cmd, "bench"))
        return cmd_bench(argc - 2, argv + 2);
    fprintf(stderr, "neatm: unknown command '%s' (see 'neatm --help')\n", cmd);
    return EXIT_USAGE;
}
