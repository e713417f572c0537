/* The neatm command: parses argv and calls the library. */
#include <neatm/neatm.h>

#include "bench.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define EXIT_USAGE 2
#define EXIT_REPLAY_DIFFERS 4 /* replay ran, but not to the recorded fitness */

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
    "  inspect GENOME  a genome's body and network in words (--dot, --svg FILE)\n"
    "  replay GENOME --spec SPEC   re-evaluate a gathering genome (--svg FILE)\n"
    "  summarize DIR   rebuild DIR/summary.json from its run folders\n"
    "  report DIR...   Figure 2, learning curves, tables and an HTML report (--out REPORT)\n"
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
    "  DIR/METHOD/run-NN/run.txt          the run's record, written when it finishes, with the\n"
    "                                     checksums of the two files above and its own\n"
    "  DIR/METHOD/run-NN/checkpoint       its state after each generation, until it finishes\n"
    "Every file is written under a temporary name (.NAME.neatm-tmp.HOST.PID.N) and renamed, so\n"
    "none is ever half-written. The folder is locked (DIR/.neatm-lock): a second run into it\n"
    "is refused; --only runs share it and each locks its own run folder. A write that fails\n"
    "stops the run at once, naming the file and the reason.\n"
    "\n"
    "options:\n"
    "  --runs N           runs per method (spec key `runs`)\n"
    "  --generations N    generations per run (spec key `generations`)\n"
    "  --seed N           master seed (spec key `seed`); same seed, same results\n"
    "  --threads N        OpenMP threads, 0 for all cores; results do not depend on it\n"
    "  --out DIR          results folder (default results/<spec name>)\n"
    "  --set KEY=VALUE    set any spec key, e.g. --set neat.population=200\n"
    "  --quiet            no progress on stderr\n"
    "  --resume           go on from each unfinished run's checkpoint, skip finished runs\n"
    "                     (refused if the spec changed beyond runs, generations, threads, or\n"
    "                     a run folder is another spec's or corrupted)\n"
    "  --only METHOD:RUN  run only that run (e.g. neatm:3), for spreading a spec's runs over\n"
    "                     machines into one folder; then `neatm summarize DIR` writes the\n"
    "                     summary of every finished run\n"
    "\n"
    "Progress goes to stderr: a live line on a terminal, one line per run otherwise.\n"
    "Ctrl-C stops after the current generation with a valid checkpoint (after the current\n"
    "run if that was its last generation; exit 130); a second Ctrl-C exits at once, leaving\n"
    "the last one. --resume goes on, bit for bit.\n"
    "exit status: 0 done, 1 could not write results, 2 bad spec, usage, checkpoint or run\n"
    "folder, 3 the folder is in use by another neatm, 130 interrupted\n";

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

static const char usage_inspect[] =
    "usage: neatm inspect GENOME [--dot] [--svg FILE]\n"
    "\n"
    "Prints a genome's network and, for gathering genomes, its body in words. --dot prints\n"
    "the network as a Graphviz digraph instead (bias and inputs in one column, a gathering\n"
    "genome's outputs named as the wheels they drive, disabled links grey and dashed, line\n"
    "width by |weight|; render it with `dot -Tsvg`); --svg FILE draws the robot body with\n"
    "its sensor cones to a stated scale, each type's FOV and range written (heading up).\n";

static const char usage_replay[] =
    "usage: neatm replay GENOME [--spec SPEC] [--seed N] [--generation G] [--svg FILE]\n"
    "                    [--html FILE]\n"
    "\n"
    "Re-evaluates a gathering genome over the spec's epochs and prints its fitness. SPEC\n"
    "defaults to the spec.resolved.yaml of the results folder the genome is in. The\n"
    "layouts are those of generation G of the run with seed N; both default to what the\n"
    "run.txt beside the genome records (the generation the champion was found in), so the\n"
    "fitness equals the one the run recorded. --svg FILE draws the end of the first\n"
    "lifetime; --html FILE writes one self-contained page (it works offline) that animates\n"
    "the lifetimes, one at a time by choice, with play, pause, speed, scrubbing, a legend,\n"
    "and sensor cones and trails on demand; FILE#paused&cones&trails&lifetime=K&step=S\n"
    "opens it at that view. Exits 4 if the fitness is not the recorded one.\n";

static const char usage_summarize[] =
    "usage: neatm summarize DIR\n"
    "\n"
    "Rebuilds DIR/summary.json from DIR/spec.resolved.yaml and every finished run folder\n"
    "DIR/METHOD/run-NN (for runs made with --only on several machines). A run folder of\n"
    "another spec, or whose files do not match their checksums, is left out with a warning.\n";

static const char usage_report[] =
    "usage: neatm report DIR... [--out REPORT]\n"
    "\n"
    "Writes a report on results folders of gathering runs (e.g. one per environment) to\n"
    "REPORT (default: report): the paper's Figure 2 (figure2.png at 300 dpi, .svg, .pdf), the\n"
    "learning curves (curves.png, .svg, .pdf), the task performance beside the paper's and the\n"
    "t-tests (table.md), every generation of every run in long format (generations.csv), and\n"
    "all of it as report.md and as one self-contained report.html.\n"
    "It runs the analysis scripts (report.py) with a Python that has numpy, scipy and\n"
    "matplotlib: $NEATM_PYTHON, else the .venv that scripts/setup.sh makes in the source\n"
    "tree (the one beside the scripts, else the one neatm was built from), else python3 on\n"
    "PATH. The scripts are those installed with neatm\n"
    "(PREFIX/share/neatm/analysis), else the source tree's.\n"
    "exit status: 0 done, 1 could not write, 2 usage or not a results folder, 3 Python, a\n"
    "package or the scripts missing\n";

static const char usage_bench[] =
    "usage: neatm bench [--steps N] [--threads N] [--seconds S] [--case NAME]\n"
    "\n"
    "Prints JSON with robot_steps_per_second for teams stepping through whole lifetimes of\n"
    "N steps (default 10000), driven by one random network (the same for all cases):\n"
    "  env1_fixed    the paper's environment 1 (5 medium, 10 large blocks), 20 robots on the\n"
    "                fixed Khepera III-like morphology\n"
    "  env1_largest  the same with the largest NEAT-M body (10 sensors, range 1, FOV pi)\n"
    "  swarm_2000    2000 robots, 1500 blocks of environment 1's mix in a 10 x 10 arena\n"
    "  env1_start_bodies  environment 1 with NEAT-M's generation-0 bodies (a fixed set of\n"
    "                20, one per lifetime in turn)\n"
    "  env1_evolved  environment 1 with an evolved NEAT-M champion's body (long range, wide\n"
    "                FOV)\n"
    "each on one thread (lifetimes repeated for at least S seconds, default 1; 0 for one)\n"
    "and with"
    " every thread (--threads, default all cores) running the same lifetimes at once;\n"
    "and network_activations_per_second for the fixed morphology's start network.\n"
    "--case NAME runs that case alone.\n";

typedef struct cli_args {
    const char *spec_path;
    const char **overrides;
    int n_overrides;
    char **owned;         /* override strings built from --runs and friends */
    int n_owned;
    const char *out_dir;
    const char *only;
    int quiet;
    int resume;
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
            if (i + 1 >= argc || argv[i + 1][0] == '\0')
                return usage_error(command, "%s needs a folder (got an empty path)", arg);
            a->out_dir = argv[++i];
        } else if (run_flags && !strcmp(arg, "--only")) {
            if (i + 1 >= argc)
                return usage_error(command, "%s needs METHOD:RUN", arg);
            a->only = argv[++i];
        } else if (run_flags && !strcmp(arg, "--resume")) {
            a->resume = 1;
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
    neatm_diag diag = {0};
    if (neatm_spec_load(a->spec_path, a->overrides, a->n_overrides, spec, &diag) == 0)
        return 0;
    neatm_diag_print(&diag, stderr);
    int errors = diag.count + diag.omitted;
    fprintf(stderr, "%d error%s in %s\n", errors, errors == 1 ? "" : "s", a->spec_path);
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
    const char *only_case = NULL;
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage_bench, stdout);
            return 0;
        }
        if (!strcmp(arg, "--case")) {
            if (i + 1 >= argc)
                return usage_error("bench", "%s needs a value", arg);
            only_case = argv[++i];
            continue;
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
    return bench_main((int)steps, (int)threads, (double)seconds, only_case, stdout);
}

/* Write a file through a temporary name, so a failure leaves nothing half-written. */
static int write_file_atomically(const char *path, int (*draw)(FILE *, void *), void *ctx)
{
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *out = fopen(tmp, "w");
    if (!out) {
        fprintf(stderr, "neatm: cannot write %s\n", path);
        return -1;
    }
    int rc = draw(out, ctx);
    rc |= fclose(out) != 0;
    if (rc == 0)
        rc = rename(tmp, path) != 0;
    if (rc) {
        remove(tmp);
        fprintf(stderr, "neatm: could not write %s\n", path);
    }
    return rc ? -1 : 0;
}

static int draw_body(FILE *out, void *ctx)
{
    return neatm_morphology_svg(ctx, out);
}

static neatm_genome *load_genome_or_complain(const char *command, const char *path)
{
    char err[512];
    neatm_genome *g = neatm_genome_load(path, err, sizeof err);
    if (!g)
        fprintf(stderr, "neatm %s: %s: %s\n", command, path, err);
    return g;
}

static int cmd_inspect(int argc, char **argv)
{
    const char *path = NULL, *svg = NULL;
    int dot = 0;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage_inspect, stdout);
            return 0;
        } else if (!strcmp(argv[i], "--dot")) {
            dot = 1;
        } else if (!strcmp(argv[i], "--svg")) {
            if (i + 1 >= argc)
                return usage_error("inspect", "%s needs a file", argv[i]);
            svg = argv[++i];
        } else if (argv[i][0] == '-') {
            return usage_error("inspect", "unknown option '%s'", argv[i]);
        } else if (!path) {
            path = argv[i];
        } else {
            return usage_error("inspect", "unexpected argument '%s'", argv[i]);
        }
    }
    if (!path)
        return usage_error("inspect", "%s", "missing GENOME");
    neatm_genome *g = load_genome_or_complain("inspect", path);
    if (!g)
        return EXIT_USAGE;
    int rc = 0;
    if (svg) {
        if (g->n_sensors == 0) {
            fprintf(stderr, "neatm inspect: %s has no body to draw\n", path);
            rc = EXIT_USAGE;
        } else {
            neatm_morphology body = neatm_genome_morphology(g);
            rc = write_file_atomically(svg, draw_body, &body) ? 1 : 0;
        }
    }
    if (rc == 0 && !svg)
        rc = (dot ? neatm_genome_dot(g, stdout) : neatm_genome_describe(g, stdout)) ? 1 : 0;
    else if (rc == 0 && dot)
        rc = neatm_genome_dot(g, stdout) ? 1 : 0;
    neatm_genome_destroy(g);
    return rc;
}

/* The seed and generation the run.txt beside the genome records, if there is one. Returns -1
 * (having said why) if there is one that does not verify. */
static int recorded_origin(const char *genome_path, uint64_t *seed, int *generation)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", genome_path);
    char *slash = strrchr(dir, '/');
    if (slash)
        slash[1] = '\0';
    else
        dir[0] = '\0';
    char path[4200], err[512];
    snprintf(path, sizeof path, "%srun.txt", dir);
    if (neatm_run_origin(path, seed, generation, err, sizeof err) >= 0)
        return 0;
    fprintf(stderr, "neatm replay: %s (or give --seed and --generation)\n", err);
    return -1;
}

typedef struct replay_job {
    const neatm_spec *spec;
    const neatm_genome *genome;
    const char *path;
    uint64_t seed;
    int generation;
    neatm_replay_result result;
    int rc;
} replay_job;

static int draw_replay(FILE *out, void *ctx)
{
    replay_job *job = ctx;
    job->rc = neatm_replay(job->spec, job->genome, job->seed, job->generation, &job->result, out);
    return job->rc;
}

/* Whose genome it is, for the replay page's title: "NEAT-M, run 3" for a genome in
 * METHOD/run-03/ of a results folder, else its path as given. */
static void genome_source(const char *path, char *out, size_t size)
{
    snprintf(out, size, "%s", path);
    const char *file = strrchr(path, '/');
    if (!file)
        return;
    const char *run = file;
    while (run > path && run[-1] != '/')
        run--;
    const char *method = run > path ? run - 1 : run;
    while (method > path && method[-1] != '/')
        method--;
    int n, end = 0;
    if (run == method || sscanf(run, "run-%d/%n", &n, &end) != 1 || run + end != file + 1)
        return;
    int len = (int)(run - 1 - method);
    if (len == 5 && !strncmp(method, "neatm", 5))
        snprintf(out, size, "NEAT-M, run %d", n);
    else if (len == 4 && !strncmp(method, "neat", 4))
        snprintf(out, size, "NEAT, run %d", n);
    else
        snprintf(out, size, "%.*s, run %d", len, method, n);
}

static int draw_html(FILE *out, void *ctx)
{
    replay_job *job = ctx;
    char source[4200];
    genome_source(job->path, source, sizeof source);
    return neatm_replay_html(job->spec, job->genome, job->seed, job->generation, source, out);
}

/* DIR/spec.resolved.yaml for a genome at DIR/METHOD/run-NN/FILE, if it exists; newly
 * allocated, or NULL. */
static char *results_folder_spec(const char *genome_path)
{
    size_t n = strlen(genome_path);
    char *path = malloc(n + sizeof "/../../spec.resolved.yaml");
    if (!path)
        return NULL;
    strcpy(path, genome_path);
    char *slash = strrchr(path, '/');
    if (slash)
        strcpy(slash, "/../../spec.resolved.yaml");
    else
        strcpy(path, "../../spec.resolved.yaml");
    if (access(path, R_OK) != 0) {
        free(path);
        return NULL;
    }
    return path;
}

/* The replay of a task other than gathering, through its replay hook: no pictures. */
static int replay_generic(const neatm_spec *spec, const char *genome_path, int pictures,
                          const unsigned long long *seed, const unsigned long long *generation)
{
    if (pictures) {
        fprintf(stderr, "neatm replay: --svg and --html draw gathering teams; task %s has "
                        "none\n", spec->task->name);
        return EXIT_USAGE;
    }
    neatm_genome *g = load_genome_or_complain("replay", genome_path);
    if (!g)
        return EXIT_USAGE;
    uint64_t run_seed = 0;
    int gen = 0;
    if ((!seed || !generation) && recorded_origin(genome_path, &run_seed, &gen)) {
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    if (seed)
        run_seed = (uint64_t)*seed;
    if (generation)
        gen = (int)*generation;
    char why[256];
    double fitness = spec->task->replay(neatm_spec_params_const(spec), spec, g, run_seed, gen,
                                        stdout, why, sizeof why);
    int rc = 0;
    if (fitness < 0) {
        fprintf(stderr, "neatm replay: %s cannot do task %s: %s\n", genome_path,
                spec->task->name, why);
        rc = EXIT_USAGE;
    } else {
        printf("recorded fitness %.17g: %s\n", g->fitness,
               g->fitness == fitness ? "the same" : "different");
        if (g->fitness != fitness) {
            fprintf(stderr, "neatm replay: the replay does not give the recorded fitness (a "
                            "different spec, seed or generation?)\n");
            rc = EXIT_REPLAY_DIFFERS;
        }
    }
    neatm_genome_destroy(g);
    return rc;
}

/* A decimal integer from 0 to max, the whole of text: no sign, no overflow (strtoull would
 * take "-1" as 2^64 - 1, strtoll clamps seeds above 2^63). Returns -1 if it is not one. */
static int parse_unsigned(const char *text, unsigned long long max, unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (*text < '0' || *text > '9' || *end || errno == ERANGE || v > max)
        return -1;
    *out = v;
    return 0;
}

static int cmd_replay(int argc, char **argv)
{
    cli_args a = {0};
    const char *genome_path = NULL, *svg = NULL, *html = NULL;
    unsigned long long seed = 0, generation = 0;
    int seed_given = 0, generation_given = 0;
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        int has_value = i + 1 < argc;
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage_replay, stdout);
            return 0;
        } else if (!strcmp(arg, "--spec") && has_value) {
            a.spec_path = argv[++i];
        } else if (!strcmp(arg, "--svg") && has_value) {
            svg = argv[++i];
        } else if (!strcmp(arg, "--html") && has_value) {
            html = argv[++i];
        } else if (!strcmp(arg, "--set") && has_value) {
            add_override(&a, argv[++i]);
        } else if (!strcmp(arg, "--seed") && has_value) {
            if (parse_unsigned(argv[++i], UINT64_MAX, &seed)) {
                free_args(&a);
                return usage_error("replay", "%s expects an integer from 0 to 2^64 - 1", arg);
            }
            seed_given = 1;
        } else if (!strcmp(arg, "--generation") && has_value) {
            if (parse_unsigned(argv[++i], INT_MAX, &generation)) {
                free_args(&a);
                return usage_error("replay", "%s expects a non-negative int", arg);
            }
            generation_given = 1;
        } else if (arg[0] == '-') {
            free_args(&a);
            return usage_error("replay", "unknown option or missing value '%s'", arg);
        } else if (!genome_path) {
            genome_path = arg;
        } else {
            free_args(&a);
            return usage_error("replay", "unexpected argument '%s'", arg);
        }
    }
    if (!genome_path) {
        free_args(&a);
        return usage_error("replay", "%s", "needs GENOME");
    }
    /* Without --spec, the spec its results folder was made with: DIR/METHOD/run-NN/GENOME
     * beside DIR/spec.resolved.yaml. */
    char *folder_spec = NULL;
    if (!a.spec_path) {
        folder_spec = results_folder_spec(genome_path);
        if (!folder_spec) {
            free_args(&a);
            return usage_error("replay", "%s", "needs --spec SPEC (no spec.resolved.yaml two "
                                               "folders above the genome)");
        }
        a.spec_path = folder_spec;
    }
    neatm_spec spec;
    int bad_spec = load_spec(&a, &spec);
    free_args(&a);
    free(folder_spec);
    if (bad_spec)
        return EXIT_USAGE;
    if (!spec.task->replay) {
        fprintf(stderr, "neatm replay: task %s (spec %s) has no replay\n", spec.task->name,
                spec.name);
        return EXIT_USAGE;
    }
    if (!neatm_gathering_of(&spec))
        return replay_generic(&spec, genome_path, svg || html, seed_given ? &seed : NULL,
                              generation_given ? &generation : NULL);
    neatm_genome *g = load_genome_or_complain("replay", genome_path);
    if (!g)
        return EXIT_USAGE;
    char why[256];
    if (neatm_replay_check(g, why, sizeof why)) {
        fprintf(stderr, "neatm replay: %s cannot drive a gathering team: %s\n", genome_path, why);
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    uint64_t run_seed = 0;
    int gen = 0;
    if ((!seed_given || !generation_given) && recorded_origin(genome_path, &run_seed, &gen)) {
        neatm_genome_destroy(g);
        return EXIT_USAGE;
    }
    if (seed_given)
        run_seed = (uint64_t)seed;
    if (generation_given)
        gen = (int)generation;
    replay_job job = {&spec, g, genome_path, run_seed, gen, {0}, 0};
    int rc = svg ? write_file_atomically(svg, draw_replay, &job) : draw_replay(NULL, &job);
    if (rc == 0 && job.rc == 0 && html)
        rc = write_file_atomically(html, draw_html, &job);
    if (rc == 0 && job.rc == 0) {
        const neatm_replay_result *r = &job.result;
        printf("fitness %.17g (raw %.6g of 120), task performance %.4g%%, over %d lifetimes "
               "(seed %llu, generation %d)\n",
               r->fitness, r->raw, r->task_performance, r->epochs,
               (unsigned long long)run_seed, gen);
        int listed = r->epochs < NEATM_MAX_REPLAY_EPOCHS ? r->epochs : NEATM_MAX_REPLAY_EPOCHS;
        for (int k = 0; k < listed; k++)
            printf("  lifetime %d: %.4g%% gathered in %d steps\n", k + 1,
                   r->epoch[k].task_performance, r->epoch[k].steps);
        if (listed < r->epochs)
            printf("  (lifetimes %d to %d counted above, not listed)\n", listed + 1, r->epochs);
        printf("recorded fitness %.17g: %s\n", g->fitness,
               g->fitness == r->fitness ? "the same" : "different");
        if (g->fitness != r->fitness) {
            fprintf(stderr, "neatm replay: the replay does not give the recorded fitness (a "
                            "different spec, seed or generation?)\n");
            neatm_genome_destroy(g);
            return EXIT_REPLAY_DIFFERS;
        }
    }
    neatm_genome_destroy(g);
    return rc || job.rc ? 1 : 0;
}

static int cmd_summarize(int argc, char **argv)
{
    if (argc == 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
        fputs(usage_summarize, stdout);
        return 0;
    }
    if (argc != 1 || argv[0][0] == '-')
        return usage_error("summarize", "%s", "expects exactly one DIR");
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_experiment_spec(argv[0], &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return EXIT_USAGE;
    }
    if (neatm_experiment_summarize(&spec, argv[0], neatm_spec_threads(&spec), stderr)) {
        fprintf(stderr, "neatm summarize: cannot write %s/summary.json: %s\n", argv[0],
                strerror(errno));
        return 1;
    }
    printf("%s/summary.json\n", argv[0]);
    return 0;
}

#define EXIT_NO_PYTHON 3 /* report: no Python, package or analysis scripts */

/* DIR/NAME if it is a file we can read (or run, for mode X_OK), in buf. */
static int usable_file(char *buf, size_t size, const char *dir, const char *name, int mode)
{
    int n = snprintf(buf, size, "%s/%s", dir, name);
    return n > 0 && (size_t)n < size && access(buf, mode) == 0;
}

/* The folder of the running binary, or "." if it cannot be told. */
static void binary_dir(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size - 1);
    char *slash = NULL;
    if (n > 0) {
        buf[n] = '\0';
        slash = strrchr(buf, '/');
    }
    if (slash)
        *slash = '\0';
    else
        snprintf(buf, size, ".");
}

/* The analysis scripts: installed beside the binary (PREFIX/bin/neatm and
 * PREFIX/share/neatm/analysis), else the source tree's (a binary in the build tree), else
 * where meson install put them. The folder goes to dir; the folders looked in to tried. */
static int find_analysis(char *dir, size_t size, char *tried, size_t tried_size)
{
    char bin[3900], candidates[3][4096], script[4200];
    binary_dir(bin, sizeof bin);
    snprintf(candidates[0], sizeof candidates[0], "%s/../%s/analysis", bin,
             NEATM_DATADIR_FROM_PREFIX);
    snprintf(candidates[1], sizeof candidates[1], "%s/analysis", NEATM_SOURCE_DIR);
    snprintf(candidates[2], sizeof candidates[2], "%s/analysis", NEATM_INSTALLED_DATADIR);
    tried[0] = '\0';
    for (int i = 0; i < 3; i++) {
        size_t length = strlen(candidates[i]);
        if (length < size && usable_file(script, sizeof script, candidates[i], "report.py", R_OK)) {
            memcpy(dir, candidates[i], length + 1);
            return 0;
        }
        size_t used = strlen(tried);
        snprintf(tried + used, tried_size - used, "%s%s", used ? ", " : "", candidates[i]);
    }
    return -1;
}

static int cmd_report(int argc, char **argv)
{
    if (argc >= 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
        fputs(usage_report, stdout);
        return 0;
    }
    if (argc == 0)
        return usage_error("report", "%s", "expects at least one results folder DIR");
    char analysis[4096], tried[3 * 4096 + 8], script[4200], venv[4200];
    if (find_analysis(analysis, sizeof analysis, tried, sizeof tried)) {
        fprintf(stderr, "neatm report: cannot find the analysis scripts (report.py) in %s: "
                        "install neatm with meson install, or run it from its build tree\n",
                tried);
        return EXIT_NO_PYTHON;
    }
    snprintf(script, sizeof script, "%s/report.py", analysis);
    /* The Python: $NEATM_PYTHON, else scripts/setup.sh's .venv beside the scripts' folder
     * (the source tree's), else the .venv of the source tree neatm was built from (an
     * installed neatm on the machine that built it), else python3 on PATH. */
    const char *python = getenv("NEATM_PYTHON");
    const char *from = python && python[0] ? "NEATM_PYTHON's " : "";
    if (!from[0]) {
        python = "python3";
        if (usable_file(venv, sizeof venv, analysis, "../.venv/bin/python3", X_OK) ||
            usable_file(venv, sizeof venv, NEATM_SOURCE_DIR, ".venv/bin/python3", X_OK))
            python = venv;
    }
    char **args = malloc((size_t)(argc + 3) * sizeof *args);
    if (!args) {
        fprintf(stderr, "neatm report: out of memory\n");
        return 1;
    }
    args[0] = (char *)python;
    args[1] = script;
    for (int i = 0; i < argc; i++)
        args[2 + i] = argv[i];
    args[argc + 2] = NULL;
    fflush(stdout);
    execvp(python, args); /* returns only if Python could not be run */
    fprintf(stderr, "neatm report: cannot run %sPython '%s': %s (install python3 with "
                    "scripts/setup.sh, or set NEATM_PYTHON)\n", from, python, strerror(errno));
    free(args);
    return EXIT_NO_PYTHON;
}

/* argv with every "--option=value" made two arguments, "--option" and "value" (at the first
 * '=', so that "--set=KEY=VALUE" works too): each command's parser then sees one form. The
 * array lives as long as the process (held here, so it is never a leak). */
static char **split_argv;

static char **split_equals(int argc, char **argv, int *new_argc)
{
    char **out = split_argv = malloc((size_t)(2 * argc + 1) * sizeof *out);
    if (!out)
        return argv;
    int n = 0;
    for (int i = 0; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (i > 0 && strncmp(argv[i], "--", 2) == 0 && eq && eq > argv[i] + 2) {
            *eq = '\0';
            out[n++] = argv[i];
            out[n++] = eq + 1;
        } else {
            out[n++] = argv[i];
        }
    }
    out[n] = NULL;
    *new_argc = n;
    return out;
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
        /* Runs named as their folders and --only name them: METHOD/run-NN, counted from 0. */
        fprintf(stderr, "\r\033[K[%.*s%*s] %s/run-%02d (of %d)  gen %d/%d  best %.4g%s  left <= %s",
                filled, "####################", width - filled, "", p->method, p->run,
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
        fprintf(stderr, "%s/run-%02d (of %d): %d generations, best fitness %.6g%s (elapsed %s)\n",
                p->method, p->run, p->runs, p->generation + 1, p->best_fitness,
                p->solved ? ", solved" : "", elapsed);
    }
    fflush(stderr);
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
    char only_method[32];
    if (a.only) {
        if (parse_only(a.only, &spec, only_method, sizeof only_method, &opt.only_run)) {
            free_args(&a);
            return EXIT_USAGE;
        }
        opt.only_method = only_method;
    }
    char message[2048] = "";
    opt.resume = a.resume;
    opt.message = message;
    opt.message_size = sizeof message;
    install_signals();
    rc = neatm_experiment_run(&spec, &opt);
    if (display.drew_line)
        fputc('\n', stderr);
    if (rc == NEATM_RUN_INTERRUPTED)
        fprintf(stderr, "neatm run: interrupted; checkpoints are in %s: the same command "
                        "with --resume goes on from there\n", opt.out_dir);
    else if (rc != NEATM_RUN_OK && message[0])
        fprintf(stderr, "neatm run: %s\n", message);
    else if (rc != NEATM_RUN_OK)
        fprintf(stderr, "neatm run: could not write results to %s\n", opt.out_dir);
    else if (!a.quiet)
        fprintf(stderr, "results in %s\n", opt.out_dir);
    free_args(&a);
    return rc;
}

int main(int argc, char **argv)
{
    /* Past `ulimit -f` a write then fails with EFBIG, reported with the file's name, instead
     * of the process dying silently. */
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        fputs(usage_main, stderr);
        return EXIT_USAGE;
    }
    argv = split_equals(argc, argv, &argc);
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
        static const struct {
            const char *topic, *usage;
        } topics[] = {{"run", usage_run},         {"validate", usage_validate},
                      {"show", usage_show},       {"bench", usage_bench},
                      {"inspect", usage_inspect}, {"replay", usage_replay},
                      {"summarize", usage_summarize}, {"report", usage_report}};
        if (argc <= 2) {
            fputs(usage_main, stdout);
            return 0;
        }
        for (size_t t = 0; t < sizeof topics / sizeof topics[0]; t++)
            if (!strcmp(argv[2], topics[t].topic)) {
                fputs(topics[t].usage, stdout);
                return 0;
            }
        fprintf(stderr, "neatm help: no command '%s' (see 'neatm --help')\n", argv[2]);
        return EXIT_USAGE;
    }
    if (!strcmp(cmd, "run"))
        return cmd_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "validate"))
        return cmd_validate(argc - 2, argv + 2);
    if (!strcmp(cmd, "show"))
        return cmd_show(argc - 2, argv + 2);
    if (!strcmp(cmd, "bench"))
        return cmd_bench(argc - 2, argv + 2);
    if (!strcmp(cmd, "inspect"))
        return cmd_inspect(argc - 2, argv + 2);
    if (!strcmp(cmd, "replay"))
        return cmd_replay(argc - 2, argv + 2);
    if (!strcmp(cmd, "summarize"))
        return cmd_summarize(argc - 2, argv + 2);
    if (!strcmp(cmd, "report"))
        return cmd_report(argc - 2, argv + 2);
    fprintf(stderr, "neatm: unknown command '%s' (see 'neatm --help')\n", cmd);
    return EXIT_USAGE;
}
