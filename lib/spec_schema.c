#include "spec_schema.h"
#include "spec_internal.h"
#include "neat_internal.h"
#include "neatm/experiment.h"
#include "sim_check.h"
#include "util.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const char *const method_names[] = {"neat", "neatm", NULL};
static const char *const bias_names[] = {"evolvable", "fixed", NULL};
static const char *const normalize_names[] = {"neat", "none", NULL};
static const char *const variation_names[] = {"independent", "one_operator", NULL};
static const char *const scope_names[] = {"child", "gene", NULL};
static const char *const candidate_names[] = {"best", "species", NULL};

#define AT(field) offsetof(neatm_spec, field)

/* Upper limits: what validates must also run, so every count is capped by what it costs (the
 * paper's values lie far inside):
 *   MAX_RUNS         one folder and one summary record per run.
 *   MAX_GENERATIONS  rows grow as generations are made, but each one stays in memory and in
 *                    generations.csv, and each checkpoint (rewritten after every generation)
 *                    holds all rows so far. The paper runs 250.
 *   MAX_POPULATION   every genome is allocated up front and evaluated every generation: 10^5
 *                    XOR genomes take some 200 MB. The paper uses 100.
 *   tasks' keys      in each task's own table (lib/task_*.c).
 *   MAX_THRESHOLD    counts only compared with (stagnation, normalisation, elitism): they cost
 *                    nothing, and past any real size they all mean "never".
 * Real-valued weights and coefficients stay within 1e6, which keeps every product finite. */
#define MAX_RUNS 100000
#define MAX_GENERATIONS 100000
#define MAX_POPULATION 100000
#define MAX_THRESHOLD 1e9

/* Sections stay contiguous: the YAML writer opens a mapping when the prefix changes. */
static const spec_key schema[] = {
    {"task", SPEC_TASK, AT(task), 0, 0, 0, 0, NULL,
     "what is evolved: a registered task (xor, gathering, or a program's own). Source: ours"},
    {"methods", SPEC_METHODS, AT(methods), 0, 0, 0, 0, method_names,
     "methods run side by side: neat (NEAT, the fixed Khepera III-like body) and neatm (NEAT-M, "
     "the body evolves). Source: paper II"},
    {"runs", SPEC_INT, AT(runs), 1, MAX_RUNS, 0, 0, NULL,
     "independent runs per method, each with a seed derived from `seed`. Source: Table I "
     "(simulation runs: 20)"},
    {"generations", SPEC_INT, AT(generations), 1, MAX_GENERATIONS, 0, 0, NULL,
     "generations per run. Source: Table I (250)"},
    {"seed", SPEC_SEED, AT(seed), 0, 0, 0, 0, NULL,
     "master seed; every run's seed derives from it: same seed, same results. Source: ours"},
    /* OpenMP threads, each with its own worlds; more than cores only costs memory. */
    {"threads", SPEC_INT, AT(threads), 0, 4096, 0, 0, NULL,
     "OpenMP threads evaluating genomes, at most one per evaluation of a generation; 0: every "
     "core, but a generation of less than 10 ms of work on one (XOR's); results do not depend "
     "on it. On a busy machine, OMP_WAIT_POLICY=passive keeps idle threads from spinning. "
     "Source: ours"},
    {"stop_when_solved", SPEC_BOOL, AT(stop_when_solved), 0, 0, 0, 0, NULL,
     "end a run at the first generation with a solution (XOR: every output right). Source: ours"},
    {"stop_at_fitness", SPEC_DOUBLE, AT(stop_at_fitness), 0, 1e9, 0, 0, NULL,
     "end a run after the first generation whose best genome's fitness (the task's, gathering: "
     "normalised) is at least this; 0: never. Source: the authors' code (gathering: 110 of 120 "
     "raw, 0.9167; Main.java:35, 103)"},
    /* How often a run saves its state; results do not depend on it (a resume may change it). */
    {"checkpoint_generations", SPEC_INT, AT(checkpoint_generations), 0, MAX_GENERATIONS, 0, 0,
     NULL,
     "write a run's checkpoint (synced to disk) every this many generations; 0: not by count. "
     "A stop (Ctrl-C, SIGTERM) always leaves one of the last finished generation; after a kill "
     "-9, --resume recomputes the generations since the last. A fast task's generation takes "
     "less than a synced checkpoint (XOR: a tenth), so there set checkpoint_generations: 0 and "
     "checkpoint_seconds: 60. Source: ours"},
    {"checkpoint_seconds", SPEC_DOUBLE, AT(checkpoint_seconds), 0, 1e9, 0, 0, NULL,
     "also write one when this many seconds of wall time have passed since the last; 0: not "
     "by time. Source: ours"},

    {"neat.population", SPEC_INT, AT(neat.population), 2, MAX_POPULATION, 0, 0, NULL,
     "genomes per generation. Source: Table I (genotype population size 100)"},
    {"neat.initial_density", SPEC_DOUBLE, AT(neat.initial_density), 0, 1, 0, 0, NULL,
     "probability of each input -> output link of a start genome (1: fully connected). Source: "
     "IV-C (NEAT starts fully connected)"},
    {"neat.weight_init", SPEC_DIST, AT(neat.weight_init), 0, 0, 0, 0, NULL,
     "distribution of start weights and of a replaced weight. Source: Table I (connection weight "
     "range [-1, 1])"},
    {"neat.weight_min", SPEC_DOUBLE, AT(neat.weight_min), -1e6, 1e6, 0, 0, NULL,
     "lowest connection weight: mutated weights are clamped to it. Source: Table I ([-1, 1])"},
    {"neat.weight_max", SPEC_DOUBLE, AT(neat.weight_max), -1e6, 1e6, 0, 0, NULL,
     "highest connection weight: mutated weights are clamped to it. Source: Table I ([-1, 1])"},
    {"neat.bias", SPEC_ENUM, AT(neat.bias), 0, 0, 0, 0, bias_names,
     "evolvable: the bias node's links evolve like any other; fixed: bias -> each output at "
     "bias_weight, never mutated. Source: IV-C"},
    {"neat.bias_weight", SPEC_DOUBLE, AT(neat.bias_weight), -1e6, 1e6, 0, 0, NULL,
     "the fixed bias link's weight (neat.bias: fixed). Source: IV-C (-1)"},
    {"neat.c1", SPEC_DOUBLE, AT(neat.c1), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of excess genes (delta = c1 E/N + c2 D/N + c3 W). Source: Table "
     "I"},
    {"neat.c2", SPEC_DOUBLE, AT(neat.c2), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of disjoint genes. Source: Table I"},
    {"neat.c3", SPEC_DOUBLE, AT(neat.c3), 0, 1e6, 0, 0, NULL,
     "compatibility coefficient of the mean weight difference of matching genes. Source: Table I"},
    {"neat.compat_threshold", SPEC_DOUBLE, AT(neat.compat_threshold), 0, 1e6, 1, 0, NULL,
     "delta_t: a genome joins the first species whose representative is closer than this. "
     "Source: Table I"},
    {"neat.normalize", SPEC_ENUM, AT(neat.normalize), 0, 0, 0, 0, normalize_names,
     "neat: divide excess and disjoint counts by the larger genome's gene count (N = 1 below "
     "normalize_min_genes); none: N = 1. Source: NEAT"},
    {"neat.normalize_min_genes", SPEC_INT, AT(neat.normalize_min_genes), 1, MAX_THRESHOLD, 0, 0,
     NULL,
     "genes below which N = 1 (neat.normalize: neat). Source: NEAT (20)"},
    {"neat.stagnation", SPEC_INT, AT(neat.stagnation), 1, MAX_THRESHOLD, 0, 0, NULL,
     "generations without improvement, in generations, after which a species gets no offspring. "
     "Source: NEAT (15)"},
    {"neat.elitism_min_size", SPEC_INT, AT(neat.elitism_min_size), 0, MAX_THRESHOLD, 0, 0, NULL,
     "a species with more members than this keeps its champion unchanged. Source: NEAT (5)"},
    {"neat.survival_threshold", SPEC_DOUBLE, AT(neat.survival_threshold), 0, 1, 1, 0, NULL,
     "fraction of each species, the fittest, allowed to breed. Source: Table I (elite portion 30 "
     "of 100)"},
    {"neat.weight_mutation", SPEC_DOUBLE, AT(neat.weight_mutation), 0, 1, 0, 0, NULL,
     "probability that an offspring's weights are mutated. Source: Table I (connection weight "
     "mutation probability)"},
    {"neat.weight_perturb", SPEC_DOUBLE, AT(neat.weight_perturb), 0, 1, 0, 0, NULL,
     "per weight of a mutated offspring: probability it is perturbed, else replaced by a draw of "
     "weight_init. Source: NEAT (0.9)"},
    {"neat.weight_perturb_dist", SPEC_DIST, AT(neat.weight_perturb_dist), 0, 0, 0, 0, NULL,
     "distribution added to a perturbed weight. Source: II-B (Gaussian; sigma ours)"},
    {"neat.disable_inherit", SPEC_DOUBLE, AT(neat.disable_inherit), 0, 1, 0, 0, NULL,
     "probability that a gene disabled in either parent is disabled in the offspring. Source: "
     "NEAT (0.75)"},
    {"neat.mutation_only", SPEC_DOUBLE, AT(neat.mutation_only), 0, 1, 0, 0, NULL,
     "fraction of offspring made by mutation alone, without crossover. Source: Table I "
     "(crossover probability 0.4)"},
    {"neat.mate_only", SPEC_DOUBLE, AT(neat.mate_only), 0, 1, 0, 0, NULL,
     "fraction of crossover offspring left unmutated. Source: NEAT's code (0.2)"},
    {"neat.interspecies", SPEC_DOUBLE, AT(neat.interspecies), 0, 1, 0, 0, NULL,
     "probability that a crossover's mate comes from another species. Source: NEAT (0.001)"},
    {"neat.add_node", SPEC_DOUBLE, AT(neat.add_node), 0, 1, 0, 0, NULL,
     "probability per offspring of an add-node mutation (splits a link). Source: Table I (node "
     "connection probability 0.1)"},
    {"neat.add_link", SPEC_DOUBLE, AT(neat.add_link), 0, 1, 0, 0, NULL,
     "probability per offspring of an add-link mutation. Source: Table I (0.1)"},
    {"neat.remove_link", SPEC_DOUBLE, AT(neat.remove_link), 0, 1, 0, 0, NULL,
     "probability per offspring of removing a link. Source: Table I (\"add or remove\" 0.1)"},
    {"neat.weight_mutation_scope", SPEC_ENUM, AT(neat.weight_mutation_scope), 0, 0, 0, 0,
     scope_names,
     "what neat.weight_mutation is the probability of (neat.variation: independent): child: all "
     "of a child's weights at once, none after a structural change; gene: each weight of each "
     "child by itself, structural change or not. Source: child: NEAT's code; gene: II-B (\"each "
     "gene in each genotype with a given probability\")"},
    {"neat.variation", SPEC_ENUM, AT(neat.variation), 0, 0, 0, 0, variation_names,
     "independent: a child is a crossover or a copy, then mutated by each operator with its "
     "own probability (neat.add_node, ...); one_operator: a child comes from exactly one "
     "operator, drawn by the rates neat.rate_* (neatm.rate_* for method neatm) over their sum, "
     "and a crossover child is not mutated. Source: independent: NEAT, II-B; one_operator: the "
     "authors' code (Encog; NEATUtil.java:77-81, NEATMUtil.java:98-146)"},
    {"neat.rate_crossover", SPEC_DOUBLE, AT(neat.rate_crossover), 0, 1, 0, 0, NULL,
     "one_operator: rate of crossover (not in a species of one). Source: the authors' code "
     "(NEATUtil.java:77, 0.5)"},
    {"neat.rate_weights", SPEC_DOUBLE, AT(neat.rate_weights), 0, 1, 0, 0, NULL,
     "one_operator: rate of the weight operator (1, 2 or 3 links or a share of them, perturbed "
     "by N(0, 0.004) or N(0, 0.2), or redrawn from neat.weight_init; docs/model.md 6.21). "
     "Source: the authors' code (NEATUtil.java:49-78, 0.493)"},
    {"neat.rate_add_node", SPEC_DOUBLE, AT(neat.rate_add_node), 0, 1, 0, 0, NULL,
     "one_operator: rate of add node. Source: the authors' code (NEATUtil.java:79, 0.001)"},
    {"neat.rate_add_link", SPEC_DOUBLE, AT(neat.rate_add_link), 0, 1, 0, 0, NULL,
     "one_operator: rate of add link. Source: the authors' code (NEATUtil.java:80, 0.005)"},
    {"neat.rate_remove_link", SPEC_DOUBLE, AT(neat.rate_remove_link), 0, 1, 0, 0, NULL,
     "one_operator: rate of remove link. Source: the authors' code (NEATUtil.java:81, 0.001)"},
    {"neat.weight_proportion", SPEC_DOUBLE, AT(neat.weight_proportion), 0, 1, 0, 0, NULL,
     "one_operator: the share of links the weight operator's N(0, 0.004) proportion row "
     "perturbs, each with this probability (one if none). Source: the authors' code "
     "(NEATUtil.java:56, 0.02)"},
    {"neat.slope", SPEC_DOUBLE, AT(neat.slope), 0, 1e6, 1, 0, NULL,
     "steepness of the sigmoid 1 / (1 + exp(-slope x)) of every node. Source: NEAT (4.9)"},
    {"neat.recurrent", SPEC_BOOL, AT(neat.recurrent), 0, 0, 0, 0, NULL,
     "links may form cycles (self-loops too), and a network keeps its state from one step to "
     "the next, reset between trials; false: feed-forward. Source: NEAT paper 5.2"},
    {"neat.solution_candidate", SPEC_ENUM, AT(neat.solution_candidate), 0, 0, 0, 0,
     candidate_names,
     "which genome of a generation takes a task's solution test (pole_nonmarkov's): best: the "
     "generation's best; species: the champion of the best species not tried since its best "
     "last rose, so each generation another species' (docs/model.md 6.23). Source: best: ours; "
     "species: NEAT's code (experiments.cpp, pole2_epoch)"},
    {"neat.crossover_average", SPEC_DOUBLE, AT(neat.crossover_average), 0, 1, 0, 0, NULL,
     "probability that a crossover gives each matching gene the mean of its parents' weights "
     "instead of either parent's (docs/model.md 6.14). Source: NEAT's code "
     "(mate_multipoint_avg_prob 0.4; 0: ours, as the paper describes crossover)"},
    {"neat.weights_after_failed_structure", SPEC_BOOL, AT(neat.weights_after_failed_structure),
     0, 0, 0, 0, NULL,
     "true: a child whose add-node or add-link draw found nothing to add has its weights "
     "mutated instead; false: it stays as it is, as in NEAT's code, where such a child is a "
     "copy (docs/model.md 6.15). Source: true: ours; false: NEAT's code (Species::reproduce)"},
    {"neat.elitism_by_offspring", SPEC_BOOL, AT(neat.elitism_by_offspring), 0, 0, 0, 0, NULL,
     "false: a species of more than neat.elitism_min_size members keeps its champion; true: "
     "one given more than that many offspring does, so a small species that breeds well keeps "
     "it too (docs/model.md 6.12). Source: false: the NEAT paper's wording; true: NEAT's code "
     "(Species::reproduce)"},
    {"neat.representative_champion", SPEC_BOOL, AT(neat.representative_champion), 0, 0, 0, 0,
     NULL,
     "false: each species' representative, the genome the next generation is compared with, "
     "is a random member; true: it is the species' champion of the generation that bred them "
     "(a new species: its founder) (docs/model.md 6.9). Source: false: ours; true: NEAT's code "
     "(Species::reproduce compares with the species' first, best, organism)"},
    {"neat.bias_value", SPEC_DOUBLE, AT(neat.bias_value), -1e6, 1e6, 0, 0, NULL,
     "the bias node's value, the input its links weigh (docs/model.md 6.5): with weights "
     "drawn and perturbed on one scale, 0.5 halves the bias's steps against the other inputs'. "
     "Source: 1: ours, and NEAT's for XOR; 0.5: NEAT's code for the pole tasks (experiments.cpp, "
     "CartPole::evalNet)"},
    {"neat.split_old_below", SPEC_INT, AT(neat.split_old_below), 0, MAX_THRESHOLD, 0, 0, NULL,
     "add node in a genome of fewer links than this walks its links oldest first, taking each "
     "with p 0.7; in larger ones (and with 0, in all) it splits a link drawn uniformly "
     "(docs/model.md 6.16). Source: 15: NEAT's earlier code; 0: NEAT 1.2.1's "
     "(Genome::mutate_add_node, the walk under if (false))"},
    {"neat.species_target", SPEC_INT, AT(neat.species_target), 0, MAX_POPULATION, 0, 0, NULL,
     "above 0: after each generation the compatibility threshold steps by neat.compat_adjust "
     "towards this many species (down when fewer, up when more; never below 0.3); 0: it stays "
     "neat.compat_threshold (docs/model.md 6.9). Source: NEAT's code (Population::epoch, "
     "commented out there: target 4, step 0.3), as rtNEAT, SharpNEAT and MultiNEAT use it; 0: "
     "the NEAT paper's experiments"},
    {"neat.compat_adjust", SPEC_DOUBLE, AT(neat.compat_adjust), 0, 1e6, 0, 0, NULL,
     "the threshold's step a generation under neat.species_target. Source: NEAT's code (0.3)"},
    {"neat.elite_share", SPEC_DOUBLE, AT(neat.elite_share), 0, 1, 0, 1, NULL,
     "0: a species keeps its champion (neat.elitism_min_size, neat.elitism_by_offspring); above "
     "0 (below 1: a species passing on all its members would never change): a species of more than neat.elitism_min_size members passes on its best "
     "floor(elite_share x members) unchanged, at most its offspring, and the population's best "
     "always survives (docs/model.md 6.12). Source: 0: NEAT; 0.3: the authors' code (Encog "
     "ml/ea/train/basic/BasicEA.java:198,565,573-585)"},
    {"neat.reevaluate_elites", SPEC_BOOL, AT(neat.reevaluate_elites), 0, 0, 0, 0, NULL,
     "true: every genome of a generation is evaluated, elites again; false: a genome passed on "
     "unchanged keeps its evaluation, scores, solved flag and task measures, and is not "
     "evaluated again (the generations.csv column evaluations counts only those evaluated; "
     "docs/model.md 6.12). With layouts and orders per_run the two give the same results, "
     "false faster. Source: true: NEAT; false: the authors' code (Encog "
     "ml/ea/train/basic/EAWorker.java:155 scores children only)"},
};

#define N_KEYS ((int)(sizeof schema / sizeof schema[0]))

const spec_key *spec_schema_find(const char *path)
{
    for (int i = 0; i < N_KEYS; i++)
        if (strcmp(schema[i].path, path) == 0)
            return &schema[i];
    return NULL;
}

const spec_key *spec_schema_find_task(const neatm_task *t, const char *path)
{
    for (int i = 0; t && i < t->n_params; i++)
        if (strcmp(t->params[i].path, path) == 0)
            return &t->params[i];
    return NULL;
}

const spec_key *spec_schema_lookup(const char *path)
{
    const spec_key *key = spec_schema_find(path);
    for (int k = 0; !key && k < neatm_task_count(); k++)
        key = spec_schema_find_task(neatm_task_at(k), path);
    return key;
}

const neatm_task *spec_schema_owner(const spec_key *key)
{
    for (int k = 0; k < neatm_task_count(); k++) {
        const neatm_task *t = neatm_task_at(k);
        if (t->n_params > 0 && key >= t->params && key < t->params + t->n_params)
            return t;
    }
    return NULL;
}

/* Every key, the spec's own then each task's: visit(key, ctx) until it returns non-zero. */
static const spec_key *each_key(int (*visit)(const spec_key *key, void *ctx), void *ctx)
{
    for (int i = 0; i < N_KEYS; i++)
        if (visit(&schema[i], ctx))
            return &schema[i];
    for (int k = 0; k < neatm_task_count(); k++) {
        const neatm_task *t = neatm_task_at(k);
        for (int i = 0; i < t->n_params; i++)
            if (visit(&t->params[i], ctx))
                return &t->params[i];
    }
    return NULL;
}

static int opens_section(const spec_key *key, void *ctx)
{
    const char *path = ctx;
    size_t n = strlen(path);
    return strncmp(key->path, path, n) == 0 && key->path[n] == '.';
}

int spec_schema_is_section(const char *path)
{
    return each_key(opens_section, (void *)path) != NULL;
}

/* The one key whose last part is exactly path ("population" -> "neat.population"), or NULL
 * if none or several are. */
typedef struct ending_search {
    const char *path;
    const char *found;
    int several;
} ending_search;

static int ends_in(const spec_key *key, void *ctx)
{
    ending_search *e = ctx;
    size_t n = strlen(e->path), m = strlen(key->path);
    if (m > n && key->path[m - n - 1] == '.' && strcmp(key->path + m - n, e->path) == 0) {
        if (e->found && strcmp(e->found, key->path) != 0)
            e->several = 1;
        e->found = key->path;
    }
    return 0;
}

typedef struct close_search {
    const char *path;
    size_t n;
    int limit;
    const char *best;
    int best_d;
} close_search;

static int closer(const spec_key *key, void *ctx)
{
    close_search *c = ctx;
    /* The distance is at least the difference in length: a key too long or too short to be
     * within the limit is not worth the quadratic comparison (nor is a huge path). */
    size_t m = strlen(key->path);
    if ((c->n > m ? c->n - m : m - c->n) > (size_t)c->limit)
        return 0;
    int d = spec_edit_distance(c->path, key->path);
    if (!c->best || d < c->best_d) {
        c->best = key->path;
        c->best_d = d;
    }
    return 0;
}

const char *spec_schema_suggest(const char *path)
{
    if (!strchr(path, '.')) {
        ending_search e = {path, NULL, 0};
        each_key(ends_in, &e);
        if (e.found && !e.several)
            return e.found;
    }
    size_t n = strlen(path);
    close_search c = {path, n, n / 3 > 2 ? (int)(n / 3) : 2, NULL, 0};
    each_key(closer, &c);
    return c.best && c.best_d <= c.limit ? c.best : NULL;
}

static const char *type_word(neatm_param_type t)
{
    switch ((int)t) {
    case SPEC_INT:
    case SPEC_SEED:
        return "an integer";
    case SPEC_DOUBLE:
        return "a number";
    case SPEC_BOOL:
        return "true or false";
    case SPEC_ENUM:
        return "a name";
    case SPEC_DIST:
        return "a distribution";
    case SPEC_TASK:
        return "a task's name";
    case SPEC_METHODS:
    default:
        return "a list of methods";
    }
}

static void list_names(const char *const *names, char *buf, size_t size)
{
    buf[0] = '\0';
    for (int i = 0; names[i]; i++) {
        size_t n = strlen(buf);
        snprintf(buf + n, size - n, "%s%s", i ? ", " : "", names[i]);
    }
}

static int find_name(const char *const *names, const char *s)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], s) == 0)
            return i;
    return -1;
}

/* The registered tasks' names, NULL-terminated, for the task key's messages. */
static const char *const *task_names(const char *names[NEATM_MAX_TASKS + 16])
{
    int n = 0;
    for (int k = 0; k < neatm_task_count() && n < NEATM_MAX_TASKS + 15; k++)
        names[n++] = neatm_task_at(k)->name;
    names[n] = NULL;
    return names;
}

static void bad_name(const spec_key *key, const spec_value *v, const char *s, neatm_diag *diag)
{
    char all[1024];
    const char *close = NULL;
    const char *tasks[NEATM_MAX_TASKS + 16];
    const char *const *names = key->type == SPEC_TASK ? task_names(tasks) : key->names;
    list_names(names, all, sizeof all);
    int n = 0;
    while (names[n])
        n++;
    close = neatm_closest_name(s, names, n);
    char shown[SPEC_EXCERPT_SIZE];
    spec_excerpt(s, shown);
    if (close)
        diag_add(diag, v->file, v->line, v->col,
                 "'%s' is not a valid value for %s (did you mean '%s'? expected one of: %s)",
                 shown, key->path, close, all);
    else
        diag_add(diag, v->file, v->line, v->col,
                 "'%s' is not a valid value for %s (expected one of: %s)", shown, key->path, all);
}

/* A limit as a reader wrote it: the angle limits carry 1e-9 of slack so that pi written in
 * decimal passes (SIM_LIMIT_FOV), and "must be in (0, 3.141592654589793]" would hide that. */
static void format_limit(double v, char *buf, size_t size)
{
    static const struct {
        double value;
        const char *name;
    } angles[] = {{M_PI, "pi"}, {-M_PI, "-pi"}, {M_PI / 2, "pi/2"}, {-M_PI / 2, "-pi/2"}};
    for (size_t k = 0; k < sizeof angles / sizeof angles[0]; k++)
        if (fabs(v - angles[k].value) <= 2e-9) {
            snprintf(buf, size, "%s", angles[k].name);
            return;
        }
    spec_format_double(v, buf, size);
}

static int check_range(const spec_key *key, const spec_value *v, double x, neatm_diag *diag)
{
    int low = key->min_open ? x <= key->min : x < key->min;
    int high = key->max_open ? x >= key->max : x > key->max;
    if (!low && !high)
        return 0;
    char lo[32], hi[32], shown[SPEC_EXCERPT_SIZE];
    if (key->type == SPEC_INT) { /* [1, 100000], not [1, 1e+05] */
        snprintf(lo, sizeof lo, "%.0f", key->min);
        snprintf(hi, sizeof hi, "%.0f", key->max);
    } else {
        format_limit(key->min, lo, sizeof lo);
        format_limit(key->max, hi, sizeof hi);
    }
    diag_add(diag, v->file, v->line, v->col, "%s = %s is out of range: must be in %s%s, %s%s",
             key->path, spec_excerpt(v->items[0], shown), key->min_open ? "(" : "[", lo, hi,
             key->max_open ? ")" : "]");
    return -1;
}

/* Where a key's value lives: in the spec for its own keys, else in the task's parameters. */
static int is_own_key(const spec_key *key)
{
    return key >= schema && key < schema + N_KEYS;
}

static char *key_slot(const spec_key *key, neatm_spec *spec)
{
    return is_own_key(key) ? (char *)spec + key->offset
                           : (char *)neatm_spec_params(spec) + key->offset;
}

static const char *key_slot_const(const spec_key *key, const neatm_spec *spec)
{
    return is_own_key(key) ? (const char *)spec + key->offset
                           : (const char *)neatm_spec_params_const(spec) + key->offset;
}

static void apply_scalar(const spec_key *key, const spec_value *v, neatm_spec *spec,
                         neatm_diag *diag)
{
    char *slot = key_slot(key, spec);
    const char *s = v->items[0];
    neatm_status err;
    char shown[SPEC_EXCERPT_SIZE];
    spec_excerpt(s, shown);
    double x;
    switch ((int)key->type) {
    case SPEC_INT:
        if (spec_parse_number(s, &x, &err)) {
            diag_add(diag, v->file, v->line, v->col, "%s expects an integer, got '%s' (%s)",
                     key->path, shown, err.message);
            return;
        }
        if (x != floor(x)) {
            diag_add(diag, v->file, v->line, v->col, "%s expects an integer, got '%s'",
                     key->path, shown);
            return;
        }
        if (check_range(key, v, x, diag) == 0)
            *(int *)slot = (int)x;
        return;
    case SPEC_SEED: {
        char *end;
        errno = 0;
        unsigned long long u = strtoull(s, &end, 10);
        if (!isdigit((unsigned char)s[0]) || *end != '\0' || errno == ERANGE) {
            diag_add(diag, v->file, v->line, v->col,
                     "%s expects a non-negative integer below 2^64, got '%s'", key->path, shown);
            return;
        }
        *(uint64_t *)slot = (uint64_t)u;
        return;
    }
    case SPEC_DOUBLE:
        if (spec_parse_number(s, &x, &err)) {
            diag_add(diag, v->file, v->line, v->col, "%s expects a number, got '%s' (%s)",
                     key->path, shown, err.message);
            return;
        }
        if (check_range(key, v, x, diag) == 0)
            *(double *)slot = x;
        return;
    case SPEC_BOOL:
        if (!strcasecmp(s, "true") || !strcasecmp(s, "yes") || !strcasecmp(s, "on"))
            *(int *)slot = 1;
        else if (!strcasecmp(s, "false") || !strcasecmp(s, "no") || !strcasecmp(s, "off"))
            *(int *)slot = 0;
        else
            diag_add(diag, v->file, v->line, v->col, "%s expects true or false, got '%s'",
                     key->path, shown);
        return;
    case SPEC_ENUM: {
        int k = find_name(key->names, s);
        if (k < 0)
            bad_name(key, v, s, diag);
        else
            *(int *)slot = k;
        return;
    }
    case SPEC_DIST:
        if (spec_parse_dist(s, (neatm_dist *)slot, &err))
            diag_add(diag, v->file, v->line, v->col, "%s: %s, got '%s'", key->path, err.message,
                     shown);
        return;
    case SPEC_TASK:
        /* Its parameters start at their defaults: the loader applies the task first. */
        if (neatm_spec_set_task(spec, s))
            bad_name(key, v, s, diag);
        return;
    default:
        return;
    }
}

static void apply_methods(const spec_key *key, const spec_value *v, neatm_spec *spec,
                          neatm_diag *diag)
{
    if (v->n_items < 1 || v->n_items > NEATM_MAX_METHODS) {
        diag_add(diag, v->file, v->line, v->col, "%s needs 1 to %d methods, got %d", key->path,
                 NEATM_MAX_METHODS, v->n_items);
        return;
    }
    neatm_method chosen[NEATM_MAX_METHODS];
    for (int i = 0; i < v->n_items; i++) {
        int k = find_name(key->names, v->items[i]);
        if (k < 0) {
            bad_name(key, v, v->items[i], diag);
            return;
        }
        for (int j = 0; j < i; j++) {
            if ((int)chosen[j] == k) {
                diag_add(diag, v->file, v->line, v->col, "%s lists '%s' twice", key->path,
                         key->names[k]);
                return;
            }
        }
        chosen[i] = (neatm_method)k;
    }
    spec->n_methods = v->n_items;
    memcpy(spec->methods, chosen, (size_t)v->n_items * sizeof chosen[0]);
}

void spec_schema_apply(const spec_key *key, const spec_value *value, neatm_spec *spec,
                       neatm_diag *diag)
{
    if (key->type == SPEC_METHODS) {
        apply_methods(key, value, spec, diag);
        return;
    }
    if (value->is_sequence) {
        diag_add(diag, value->file, value->line, value->col, "%s expects %s, got a list",
                 key->path, type_word(key->type));
        return;
    }
    apply_scalar(key, value, spec, diag);
}

/* A check of several keys fails: the message goes to the first of keys that the spec sets
 * (so it points at a line to change), else to the top of the spec. */
static void report_keys(const spec_where *where, const char *const *keys, neatm_diag *diag,
                        const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    for (int i = 0; keys[i]; i++) {
        const spec_value *v = where->locate(where->ctx, keys[i]);
        if (v) {
            diag_add(diag, v->file, v->line, v->col, "%s", msg);
            return;
        }
    }
    diag_add(diag, where->file, 1, 1, "%s", msg);
}

typedef struct task_problem {
    const spec_where *where;
    neatm_diag *diag;
} task_problem;

static void report_task_problem(void *ctx, const char *const *keys, const char *message)
{
    task_problem *tp = ctx;
    report_keys(tp->where, keys, tp->diag, "%s", message);
}

/* A team's member is scored with its collaborators, which change: its last evaluation is no
 * evaluation of it now, so a team evaluates its elites again. */
static void check_kept_elites(const neatm_spec *spec, const spec_where *where, neatm_diag *diag)
{
    static const char *const keys[] = {"neat.reevaluate_elites", "team.roles", NULL};
    int roles = spec->task && spec->task->roles ? spec->task->roles(neatm_spec_params_const(spec))
                                               : 1;
    if (!spec->neat.reevaluate_elites && roles > 1)
        report_keys(where, keys, diag,
                    "neat.reevaluate_elites false needs a homogeneous team (team.roles 1): a "
                    "role's elite is scored with collaborators that change");
}

/* One-operator variation draws a child's operator by the rates of its method's def (the
 * task may set its own for a method, as gathering does for neatm): some must be above 0. */
static void check_operator_rates(const neatm_spec *spec, const spec_where *where,
                                 neatm_diag *diag)
{
    static const char *const rate_keys[] = {
        "neat.variation", "neat.rate_crossover", "neat.rate_weights", "neat.rate_add_node",
        "neat.rate_add_link", "neat.rate_remove_link", "neatm.rate_crossover",
        "neatm.rate_weights", "neatm.rate_add_node", "neatm.rate_add_link",
        "neatm.rate_remove_link", "neatm.rate_position", "neatm.rate_fov_range",
        "neatm.rate_number", NULL};
    if (spec->neat.variation != NEATM_VARIATION_ONE_OPERATOR)
        return;
    for (int m = 0; m < spec->n_methods; m++) {
        neatm_neat_def def = neatm_experiment_def(spec, spec->methods[m]);
        double rates[NEAT_MAX_OPS], sum = 0.0;
        int n = neat_operator_rates(&def, rates);
        for (int k = 0; k < n; k++)
            sum += rates[k];
        if (sum > 0.0)
            continue;
        report_keys(where, rate_keys, diag,
                    "neat.variation one_operator: every operator rate of method %s is 0: set "
                    "one of %s.rate_* above 0", neatm_method_name(spec->methods[m]),
                    spec->methods[m] == NEATM_METHOD_NEATM ? "neatm" : "neat");
    }
}

void spec_schema_check(const neatm_spec *spec, const spec_where *where, neatm_diag *diag)
{
    static const char *const method_keys[] = {"methods", "task", NULL};
    static const char *const weight_keys[] = {"neat.weight_min", "neat.weight_max", NULL};
    for (int m = 0; m < spec->n_methods; m++)
        if (spec->methods[m] == NEATM_METHOD_NEATM && !spec->task->has_body)
            report_keys(where, method_keys, diag,
                        "method neatm needs a body: task %s has none (use task: gathering)",
                        spec->task->name);
    if (spec->neat.weight_min >= spec->neat.weight_max)
        report_keys(where, weight_keys, diag,
                    "neat.weight_min (%g) must be below neat.weight_max (%g)",
                    spec->neat.weight_min, spec->neat.weight_max);
    check_operator_rates(spec, where, diag);
    check_kept_elites(spec, where, diag);
    /* The task's rules between its keys (each key alone is in range by now). */
    if (spec->task->check) {
        task_problem tp = {where, diag};
        spec->task->check(neatm_spec_params_const(spec), report_task_problem, &tp);
    }
}

static void format_value(const spec_key *key, const neatm_spec *spec, char *buf, size_t size)
{
    const char *slot = key_slot_const(key, spec);
    switch ((int)key->type) {
    case SPEC_INT:
        snprintf(buf, size, "%d", *(const int *)slot);
        return;
    case SPEC_SEED:
        snprintf(buf, size, "%llu", (unsigned long long)*(const uint64_t *)slot);
        return;
    case SPEC_DOUBLE:
        spec_format_double(*(const double *)slot, buf, size);
        return;
    case SPEC_BOOL:
        snprintf(buf, size, "%s", *(const int *)slot ? "true" : "false");
        return;
    case SPEC_ENUM:
        snprintf(buf, size, "%s", key->names[*(const int *)slot]);
        return;
    case SPEC_DIST:
        spec_format_dist((const neatm_dist *)slot, buf, size);
        return;
    case SPEC_TASK:
        snprintf(buf, size, "%s", neatm_spec_task_name(spec));
        return;
    case SPEC_METHODS: {
        size_t n = (size_t)snprintf(buf, size, "[");
        for (int i = 0; i < spec->n_methods && n < size; i++)
            n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? ", " : "",
                                  key->names[spec->methods[i]]);
        if (n < size)
            snprintf(buf + n, size - n, "]");
        return;
    }
    default:
        buf[0] = '\0';
        return;
    }
}

int spec_schema_count(void)
{
    return N_KEYS;
}

const spec_key *spec_schema_at(int i)
{
    return &schema[i];
}

void spec_schema_format(const spec_key *key, const neatm_spec *spec, char *buf, size_t size)
{
    format_value(key, spec, buf, size);
}

/* The spec's own keys, then its task's: key i of count. */
static int key_count(const neatm_spec *spec)
{
    return N_KEYS + spec->task->n_params;
}

static const spec_key *key_at(const neatm_spec *spec, int i)
{
    return i < N_KEYS ? &schema[i] : &spec->task->params[i - N_KEYS];
}

void neatm_spec_write(const neatm_spec *spec, FILE *out)
{
    const char *open = ""; /* the section currently open, "" at top level */
    size_t open_len = 0;
    for (int i = 0; i < key_count(spec); i++) {
        const spec_key *key = key_at(spec, i);
        const char *path = key->path;
        const char *dot = strrchr(path, '.');
        size_t section_len = dot ? (size_t)(dot - path) : 0;
        if (section_len != open_len || strncmp(path, open, section_len) != 0) {
            if (section_len > 0)
                neatm_fprintf(out, "%.*s:\n", (int)section_len, path);
            open = path;
            open_len = section_len;
        }
        char value[256];
        format_value(key, spec, value, sizeof value);
        neatm_fprintf(out, "%s%s: %s\n", section_len ? "  " : "", dot ? dot + 1 : path, value);
    }
}

int neatm_spec_diff(const neatm_spec *a, const neatm_spec *b, const char *const *ignore,
                    char *out, size_t out_size)
{
    int n = 0;
    out[0] = '\0';
    /* Specs of two tasks differ in the task; their parameters cannot be compared. */
    int keys = a->task == b->task ? key_count(a) : N_KEYS;
    for (int i = 0; i < keys; i++) {
        const spec_key *key = key_at(a, i);
        int skip = 0;
        for (int k = 0; ignore && ignore[k]; k++)
            skip |= strcmp(ignore[k], key->path) == 0;
        char va[256], vb[256];
        format_value(key, a, va, sizeof va);
        format_value(key, b, vb, sizeof vb);
        if (skip || strcmp(va, vb) == 0)
            continue;
        size_t used = strlen(out);
        snprintf(out + used, out_size - used, "%s%s: %s -> %s", n ? ", " : "", key->path, va,
                 vb);
        n++;
    }
    return n;
}
