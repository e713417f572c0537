/* A task of your own, run with the whole harness through the public API alone: its spec
 * section (`majority.bits`, `majority.margin`), checkpoints and --resume, the results folder
 * and its summary, and replay. The task: output 1 when most of the `bits` inputs are on.
 *
 *   own_task run SPEC OUT [--resume] [--crash-after N]
 *   own_task summarize OUT
 *   own_task replay OUT/neat/run-00/champion.genome
 *
 * --crash-after N kills the process (SIGKILL) after generation N has been checkpointed, for
 * testing --resume. Build: cc own_task.c $(pkg-config --cflags --libs neatm). */
#include <neatm/neatm.h>

#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The task's parameters, the keys of its spec section and their limits. */
typedef struct majority_params {
    int bits;        /* inputs: every one of the 2^bits cases is a test */
    double margin;   /* an output counts as right when this far on the right side of 0.5 */
} majority_params;

static const neatm_param majority_keys[] = {
    {"majority.bits", NEATM_PARAM_INT, offsetof(majority_params, bits), 1, 9, 0, 0, NULL,
     "inputs; the output should be 1 when most of them are on"},
    {"majority.margin", NEATM_PARAM_DOUBLE, offsetof(majority_params, margin), 0, 0.5, 0, 1,
     NULL, "how far past 0.5 a right output must be"},
};

static void majority_defaults(void *params)
{
    majority_params *p = params;
    p->bits = 3;
    p->margin = 0.0;
}

/* The network's inputs follow the parameters. */
static void majority_configure(const void *params, neatm_method method, neatm_neat_def *def)
{
    (void)method;
    def->n_inputs = ((const majority_params *)params)->bits;
}

/* The NEAT paper's XOR fitness generalised: (cases - total error)^2; solved when every case
 * is right. Deterministic, so that a replay gives the recorded fitness. */
static neatm_eval majority_evaluate(void *ctx, neatm_network *net, const neatm_genome *g,
                                    neatm_trial *trial)
{
    const majority_params *p = ctx;
    int cases = 1 << p->bits, right = 0;
    double in[9], error = 0.0;
    (void)g;
    (void)trial;
    for (int c = 0; c < cases; c++) {
        int on = 0;
        for (int b = 0; b < p->bits; b++) {
            in[b] = (c >> b) & 1;
            on += (c >> b) & 1;
        }
        double want = 2 * on > p->bits, out = 0.5;
        neatm_network_activate(net, in, p->bits, &out, 1);
        error += fabs(out - want);
        right += want > 0.5 ? out > 0.5 + p->margin : out < 0.5 - p->margin;
    }
    neatm_eval e;
    e.fitness = (cases - error) * (cases - error);
    e.score = 100.0 * right / cases;
    e.solved = right == cases;
    return e;
}

/* Its own columns of generations.csv. */
static const neatm_column majority_columns[] = {{"best_cases_right", 1}, {"mean_score", 0}};

static void majority_generation_values(const void *params, const neatm_population *pop,
                                       double *values)
{
    const majority_params *p = params;
    int n = neatm_population_size(pop);
    const neatm_genome *best = neatm_population_genome(pop, neatm_population_best_index(pop));
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += neatm_population_genome(pop, i)->score;
    values[0] = floor(best->score * (1 << p->bits) / 100.0 + 0.5);
    values[1] = sum / n;
}

/* Its own fields of summary.json. */
static void majority_summary(const void *params, const neatm_spec *spec, FILE *out)
{
    (void)spec;
    fprintf(out, "  \"majority_bits\": %d,\n", ((const majority_params *)params)->bits);
}

static double majority_replay(const void *params, const neatm_spec *spec,
                              const neatm_genome *g, uint64_t run_seed, int generation,
                              FILE *out, char *err, size_t err_size)
{
    (void)run_seed;
    (void)generation;
    const majority_params *p = params;
    neatm_network *net = neatm_network_compile(g, spec->neat.slope);
    if (!net || net->n_inputs != p->bits || net->n_outputs != 1) {
        snprintf(err, err_size, "not a network of %d inputs and one output", p->bits);
        neatm_network_destroy(net);
        return -1.0;
    }
    neatm_eval e = majority_evaluate((void *)params, net, g, NULL);
    neatm_network_destroy(net);
    fprintf(out, "fitness %.17g, %.4g%% of the cases right\n", e.fitness, e.score);
    return e.fitness;
}

static const neatm_task majority_task = {
    NEATM_TASK_INIT, /* its size and version, checked when it is registered */
    .name = "majority",
    .help = "output 1 when most inputs are on",
    .params_size = sizeof(majority_params),
    .params = majority_keys,
    .n_params = 2,
    .defaults = majority_defaults,
    .n_inputs = 3,
    .n_outputs = 1,
    .configure = majority_configure,
    .evaluate = majority_evaluate,
    .columns = majority_columns,
    .n_columns = 2,
    .generation_values = majority_generation_values,
    .summary_fields = majority_summary,
    .replay = majority_replay,
};

typedef struct crash {
    int after; /* generations, -1: never */
} crash;

static void progress(void *ctx, const neatm_progress *p)
{
    const crash *c = ctx;
    printf("%s/run-%02d generation %d best %.6g%s\n", p->method, p->run, p->generation,
           p->best_fitness, p->solved ? " solved" : "");
    fflush(stdout);
    if (c->after >= 0 && p->generation + 1 >= c->after && !p->run_finished)
        raise(SIGKILL); /* as a crash would: the checkpoint of this generation is on disk */
}

static int run(int argc, char **argv)
{
    const char *spec_path = argv[0], *out_dir = argv[1];
    crash c = {-1};
    int resume = 0;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--resume"))
            resume = 1;
        else if (!strcmp(argv[i], "--crash-after") && i + 1 < argc)
            c.after = atoi(argv[++i]);
        else
            return fprintf(stderr, "own_task: unknown option '%s'\n", argv[i]), 2;
    }
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_spec_load(spec_path, NULL, 0, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    char message[1024] = "";
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = out_dir;
    opt.progress = progress;
    opt.progress_ctx = &c;
    opt.resume = resume;
    opt.message = message;
    opt.message_size = sizeof message;
    int rc = neatm_experiment_run(&spec, &opt);
    if (rc != NEATM_RUN_OK)
        fprintf(stderr, "own_task: %s\n", message[0] ? message : "interrupted");
    return rc;
}

static int summarize(const char *dir)
{
    neatm_spec spec;
    neatm_diag diag = {0};
    if (neatm_experiment_spec(dir, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    if (neatm_experiment_summarize(&spec, dir, neatm_spec_threads(&spec), stderr))
        return perror("own_task: summary.json"), 1;
    printf("%s/summary.json\n", dir);
    return 0;
}

/* GENOME in DIR/METHOD/run-NN/: the spec from DIR/spec.resolved.yaml. */
static int replay(const char *genome_path)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/../../", genome_path);
    if (strrchr(genome_path, '/'))
        snprintf(dir, sizeof dir, "%.*s/../..", (int)(strrchr(genome_path, '/') - genome_path),
                 genome_path);
    neatm_spec spec;
    neatm_diag diag = {0};
    char err[256];
    if (neatm_experiment_spec(dir, &spec, &diag)) {
        neatm_diag_print(&diag, stderr);
        neatm_diag_free(&diag);
        return 2;
    }
    neatm_genome *g = neatm_genome_load(genome_path, err, sizeof err);
    if (!g)
        return fprintf(stderr, "own_task: %s: %s\n", genome_path, err), 2;
    double fitness = spec.task->replay(neatm_spec_params_const(&spec), &spec, g, 0, 0, stdout,
                                       err, sizeof err);
    int same = fitness == g->fitness;
    printf("recorded fitness %.17g: %s\n", g->fitness, same ? "the same" : "different");
    neatm_genome_destroy(g);
    return same ? 0 : 4;
}

int main(int argc, char **argv)
{
    char err[256];
    if (neatm_task_register(&majority_task, err, sizeof err)) {
        fprintf(stderr, "own_task: %s\n", err);
        return 1;
    }
    if (argc >= 4 && !strcmp(argv[1], "run"))
        return run(argc - 2, argv + 2);
    if (argc == 3 && !strcmp(argv[1], "summarize"))
        return summarize(argv[2]);
    if (argc == 3 && !strcmp(argv[1], "replay"))
        return replay(argv[2]);
    fprintf(stderr, "usage: own_task run SPEC OUT [--resume] [--crash-after N]\n"
                    "       own_task summarize OUT\n"
                    "       own_task replay GENOME\n");
    return 2;
}
