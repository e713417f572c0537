/* A task of your own, defined outside the library through its public API alone: the
 * majority task (output 1 when most of the `bits` inputs are on), with its spec section
 * (`majority.bits`, `majority.margin`), its own columns of generations.csv, a field of
 * summary.json and a replay. Built two ways (examples/meson.build):
 *
 *   a plugin, own_task.so, that the neatm command loads, so that every command works on
 *   the task's specs and results folders with the whole harness:
 *     neatm run examples/own_task.spec --plugin build/examples/own_task.so
 *     NEATM_PLUGINS=build/examples/own_task.so neatm summarize results/own_task
 *   its entry point is neatm_plugin_init (include/neatm/task.h), at the end of this file;
 *
 *   linked into a program of your own, own_task_program.c, which registers the task through
 *   the same entry point and runs it through neatm_experiment_run.
 *
 * Build the plugin outside this tree:
 *   cc -shared -fPIC own_task.c -o own_task.so $(pkg-config --cflags --libs neatm) */
#include <neatm/neatm.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>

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
        sum += neatm_genome_score(neatm_population_genome(pop, i));
    values[0] = floor(neatm_genome_score(best) * (1 << p->bits) / 100.0 + 0.5);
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
                              FILE *out, neatm_status *status)
{
    (void)run_seed;
    (void)generation;
    const majority_params *p = params;
    /* The network its run evaluated it with: recurrent under neat.recurrent. */
    neatm_network *net = neatm_network_compile_for(&spec->neat, g);
    if (!net || neatm_network_inputs(net) != p->bits ||
        neatm_network_outputs(net) != 1) {
        neatm_status_set(status, NEATM_STATUS_INVALID, "not a network of %d inputs and one output",
                         p->bits);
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


/* The plugin's entry point, which the neatm command calls once on loading it; a program that
 * links this file calls it too (own_task_program.c). */
NEATM_API int neatm_plugin_init(neatm_status *status)
{
    return neatm_task_register(&majority_task, status);
}
