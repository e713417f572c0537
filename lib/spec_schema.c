#include "spec_schema.h"
#include "spec_internal.h"
#include "sim_check.h"
#include "util.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const char *const task_names[] = {"xor", "gathering", NULL};
static const char *const method_names[] = {"neat", "neatm", NULL};
static const char *const bias_names[] = {"evolvable", "fixed", NULL};
static const char *const normalize_names[] = {"neat", "none", NULL};
static const char *const motion_names[] = {"differential", "vector", NULL}; /* neatm_motion */

#define AT(field) offsetof(neatm_spec, field)

/* Upper limits: what validates must also run, so every count is capped by what it costs (the
 * paper's values lie far inside):
 *   MAX_RUNS         one folder and one summary record per run.
 *   MAX_GENERATIONS  rows grow as generations are made, but each one stays in memory and in
 *                    generations.csv, and each checkpoint (rewritten after every generation)
 *                    holds all rows so far. The paper runs 250.
 *   MAX_POPULATION   every genome is allocated up front and evaluated every generation: 10^5
 *                    XOR genomes take some 200 MB. The paper uses 100.
 *   MAX_EPOCHS       lifetimes per genome per generation, each a slot of the generation's
 *                    results: with MAX_POPULATION at most 10^7 slots (240 MB). The paper: 5.
 *   sim.*            the simulator's own table (sim_check.h), which the C API holds defs to.
 *   MAX_THRESHOLD    counts only compared with (stagnation, normalisation, elitism): they cost
 *                    nothing, and past any real size they all mean "never".
 * Real-valued weights and coefficients stay within 1e6, which keeps every product finite. */
#define MAX_RUNS 100000
#define MAX_GENERATIONS 100000
#define MAX_POPULATION 100000
#define MAX_EPOCHS 100
#define MAX_THRESHOLD 1e9

/* Sections stay contiguous: the YAML writer opens a mapping when the prefix changes. */
static const spec_key schema[] = {
    {"task", SPEC_ENUM, AT(task), 0, 0, 0, 0, task_names, "what is evolved"},
    {"methods", SPEC_METHODS, AT(methods), 0, 0, 0, 0, method_names,
     "methods run side by side"},
    {"runs", SPEC_INT, AT(runs), 1, MAX_RUNS, 0, 0, NULL, "independent runs per method"},
    {"generations", SPEC_INT, AT(generations), 1, MAX_GENERATIONS, 0, 0, NULL,
     "generations per run"},
    {"seed", SPEC_SEED, AT(seed), 0, 0, 0, 0, NULL, "master seed"},
    /* OpenMP threads, each with its own worlds; more than cores only costs memory. */
    {"threads", SPEC_INT, AT(threads), 0, 4096, 0, 0, NULL, "0: all cores"},
    {"stop_when_solved", SPEC_BOOL, AT(stop_when_solved), 0, 0, 0, 0, NULL,
     "end a run at its first solution"},

    {"neat.population", SPEC_INT, AT(neat.population), 2, MAX_POPULATION, 0, 0, NULL, ""},
    {"neat.initial_density", SPEC_DOUBLE, AT(neat.initial_density), 0, 1, 0, 0, NULL, ""},
    {"neat.weight_init", SPEC_DIST, AT(neat.weight_init), 0, 0, 0, 0, NULL, ""},
    {"neat.weight_min", SPEC_DOUBLE, AT(neat.weight_min), -1e6, 1e6, 0, 0, NULL, ""},
    {"neat.weight_max", SPEC_DOUBLE, AT(neat.weight_max), -1e6, 1e6, 0, 0, NULL, ""},
    {"neat.bias", SPEC_ENUM, AT(neat.bias), 0, 0, 0, 0, bias_names, ""},
    {"neat.bias_weight", SPEC_DOUBLE, AT(neat.bias_weight), -1e6, 1e6, 0, 0, NULL, ""},
    {"neat.c1", SPEC_DOUBLE, AT(neat.c1), 0, 1e6, 0, 0, NULL, ""},
    {"neat.c2", SPEC_DOUBLE, AT(neat.c2), 0, 1e6, 0, 0, NULL, ""},
    {"neat.c3", SPEC_DOUBLE, AT(neat.c3), 0, 1e6, 0, 0, NULL, ""},
    {"neat.compat_threshold", SPEC_DOUBLE, AT(neat.compat_threshold), 0, 1e6, 1, 0, NULL, ""},
    {"neat.normalize", SPEC_ENUM, AT(neat.normalize), 0, 0, 0, 0, normalize_names, ""},
    {"neat.normalize_min_genes", SPEC_INT, AT(neat.normalize_min_genes), 1, MAX_THRESHOLD, 0, 0,
     NULL, ""},
    {"neat.stagnation", SPEC_INT, AT(neat.stagnation), 1, MAX_THRESHOLD, 0, 0, NULL, ""},
    {"neat.elitism_min_size", SPEC_INT, AT(neat.elitism_min_size), 0, MAX_THRESHOLD, 0, 0, NULL,
     ""},
    {"neat.survival_threshold", SPEC_DOUBLE, AT(neat.survival_threshold), 0, 1, 1, 0, NULL,
     ""},
    {"neat.weight_mutation", SPEC_DOUBLE, AT(neat.weight_mutation), 0, 1, 0, 0, NULL, ""},
    {"neat.weight_perturb", SPEC_DOUBLE, AT(neat.weight_perturb), 0, 1, 0, 0, NULL, ""},
    {"neat.weight_perturb_dist", SPEC_DIST, AT(neat.weight_perturb_dist), 0, 0, 0, 0, NULL,
     ""},
    {"neat.disable_inherit", SPEC_DOUBLE, AT(neat.disable_inherit), 0, 1, 0, 0, NULL, ""},
    {"neat.mutation_only", SPEC_DOUBLE, AT(neat.mutation_only), 0, 1, 0, 0, NULL, ""},
    {"neat.mate_only", SPEC_DOUBLE, AT(neat.mate_only), 0, 1, 0, 0, NULL, ""},
    {"neat.interspecies", SPEC_DOUBLE, AT(neat.interspecies), 0, 1, 0, 0, NULL, ""},
    {"neat.add_node", SPEC_DOUBLE, AT(neat.add_node), 0, 1, 0, 0, NULL, ""},
    {"neat.add_link", SPEC_DOUBLE, AT(neat.add_link), 0, 1, 0, 0, NULL, ""},
    {"neat.remove_link", SPEC_DOUBLE, AT(neat.remove_link), 0, 1, 0, 0, NULL, ""},
    {"neat.slope", SPEC_DOUBLE, AT(neat.slope), 0, 1e6, 1, 0, NULL, ""},

    {"epochs", SPEC_INT, AT(epochs), 1, MAX_EPOCHS, 0, 0, NULL, "lifetimes per genome"},

    /* The simulator's limits come from its own table (sim_check.h): a spec that loads runs. */
    {"sim.robots", SPEC_INT, AT(sim.robots), SIM_LIMIT_COUNT, NULL, ""},
    {"sim.small_blocks", SPEC_INT, AT(sim.blocks[0]), SIM_LIMIT_COUNT, NULL, ""},
    {"sim.medium_blocks", SPEC_INT, AT(sim.blocks[1]), SIM_LIMIT_COUNT, NULL, ""},
    {"sim.large_blocks", SPEC_INT, AT(sim.blocks[2]), SIM_LIMIT_COUNT, NULL, ""},
    {"sim.steps", SPEC_INT, AT(sim.steps), SIM_LIMIT_STEPS, NULL, ""},
    {"sim.max_step", SPEC_DOUBLE, AT(sim.max_step), SIM_LIMIT_MAX_STEP, NULL, ""},
    {"sim.motion", SPEC_ENUM, AT(sim.motion), 0, 0, 0, 0, motion_names,
     "differential: two wheel motors (docs/model.md 2); vector: the earlier model, for comparison"},
    {"sim.wheel_base", SPEC_DOUBLE, AT(sim.wheel_base), SIM_LIMIT_WHEEL_BASE, NULL,
     "distance between the two wheels (differential motion)"},
    {"sim.robot_diameter", SPEC_DOUBLE, AT(sim.robot_diameter), SIM_LIMIT_ROBOT_DIAMETER, NULL,
     ""},
    {"sim.grip_distance", SPEC_DOUBLE, AT(sim.grip_distance), SIM_LIMIT_GRIP_DISTANCE, NULL, ""},
    {"sim.wait_for_help", SPEC_INT, AT(sim.wait_for_help), SIM_LIMIT_WAIT_FOR_HELP, NULL, ""},
    {"sim.robots_in_zone", SPEC_BOOL, AT(sim.robots_in_zone), 0, 0, 0, 0, NULL, ""},
    {"sim.spatial_hash", SPEC_BOOL, AT(sim.spatial_hash), 0, 0, 0, 0, NULL, ""},

    {"neatm.initial_density", SPEC_DOUBLE, AT(neatm_initial_density), 0, 1, 0, 0, NULL, ""},
    {"neatm.position_mutation", SPEC_DOUBLE, AT(neatm.position_mutation), 0, 1, 0, 0, NULL, ""},
    {"neatm.fov_range_mutation", SPEC_DOUBLE, AT(neatm.fov_range_mutation), 0, 1, 0, 0, NULL,
     ""},
    {"neatm.number_mutation", SPEC_DOUBLE, AT(neatm.number_mutation), 0, 1, 0, 0, NULL, ""},
    {"neatm.position_dist", SPEC_DIST, AT(neatm.position_dist), 0, 0, 0, 0, NULL, ""},
    {"neatm.fov_range_dist", SPEC_DIST, AT(neatm.fov_range_dist), 0, 0, 0, 0, NULL, ""},
    {"neatm.add_ir", SPEC_DOUBLE, AT(neatm.add_ir), 0, 1, 0, 0, NULL, ""},
    {"neatm.new_link_density", SPEC_DOUBLE, AT(neatm.new_link_density), 0, 1, 0, 0, NULL, ""},
    {"neatm.ir_weight_sigma", SPEC_DOUBLE, AT(neatm.weight_sigma[0]), 0, 1e6, 0, 0, NULL, ""},
    {"neatm.ultrasonic_weight_sigma", SPEC_DOUBLE, AT(neatm.weight_sigma[1]), 0, 1e6, 0, 0, NULL,
     ""},
    {"neatm.start_ir", SPEC_INT, AT(neatm.start_sensors[0]), 0, NEATM_MAX_SENSOR_GENES, 0, 0,
     NULL, ""},
    {"neatm.start_ultrasonic", SPEC_INT, AT(neatm.start_sensors[1]), 0, NEATM_MAX_SENSOR_GENES,
     0, 0, NULL, ""},
    {"neatm.max_sensors", SPEC_INT, AT(neatm.max_sensors), 1, NEATM_MAX_SENSOR_GENES, 0, 0, NULL,
     ""},
    {"neatm.min_spacing", SPEC_DOUBLE, AT(neatm.min_spacing), 0, M_PI, 0, 0, NULL, ""},
    {"neatm.fov_min", SPEC_DOUBLE, AT(neatm.fov_min), SIM_LIMIT_FOV, NULL, ""},
    {"neatm.fov_max", SPEC_DOUBLE, AT(neatm.fov_max), SIM_LIMIT_FOV, NULL, ""},
    {"neatm.range_min", SPEC_DOUBLE, AT(neatm.range_min), SIM_LIMIT_RANGE, NULL, ""},
    {"neatm.range_max", SPEC_DOUBLE, AT(neatm.range_max), SIM_LIMIT_RANGE, NULL, ""},
    {"neatm.c4", SPEC_DOUBLE, AT(neatm.c4), 0, 1e6, 0, 0, NULL, ""},
    {"neatm.c5", SPEC_DOUBLE, AT(neatm.c5), 0, 1e6, 0, 0, NULL, ""},
    {"neatm.c6", SPEC_DOUBLE, AT(neatm.c6), 0, 1e6, 0, 0, NULL, ""},
    {"neatm.c7", SPEC_DOUBLE, AT(neatm.c7), 0, 1e6, 0, 0, NULL, ""},
};

#define N_KEYS ((int)(sizeof schema / sizeof schema[0]))

const spec_key *spec_schema_find(const char *path)
{
    for (int i = 0; i < N_KEYS; i++)
        if (strcmp(schema[i].path, path) == 0)
            return &schema[i];
    return NULL;
}

int spec_schema_is_section(const char *path)
{
    size_t n = strlen(path);
    for (int i = 0; i < N_KEYS; i++)
        if (strncmp(schema[i].path, path, n) == 0 && schema[i].path[n] == '.')
            return 1;
    return 0;
}

/* The one key whose last part is exactly path ("population" -> "neat.population"), or NULL
 * if none or several are. */
static const char *key_ending_in(const char *path)
{
    const char *found = NULL;
    size_t n = strlen(path);
    for (int i = 0; i < N_KEYS; i++) {
        const char *key = schema[i].path;
        size_t m = strlen(key);
        if (m > n && key[m - n - 1] == '.' && strcmp(key + m - n, path) == 0) {
            if (found)
                return NULL;
            found = key;
        }
    }
    return found;
}

const char *spec_schema_suggest(const char *path)
{
    const char *section_less = strchr(path, '.') ? NULL : key_ending_in(path);
    if (section_less)
        return section_less;
    const char *best = NULL;
    int best_d = 0;
    size_t n = strlen(path);
    int limit = n / 3 > 2 ? (int)(n / 3) : 2;
    for (int i = 0; i < N_KEYS; i++) {
        /* The distance is at least the difference in length: a key too long or too short to
         * be within the limit is not worth the quadratic comparison (nor is a huge path). */
        size_t m = strlen(schema[i].path);
        if ((n > m ? n - m : m - n) > (size_t)limit)
            continue;
        int d = spec_edit_distance(path, schema[i].path);
        if (!best || d < best_d) {
            best = schema[i].path;
            best_d = d;
        }
    }
    return best && best_d <= limit ? best : NULL;
}

static const char *type_word(spec_type t)
{
    switch (t) {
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

static void bad_name(const spec_key *key, const spec_value *v, const char *s, neatm_diag *diag)
{
    char all[256];
    const char *close = NULL;
    list_names(key->names, all, sizeof all);
    int best = 3; /* suggest only names within two edits, the closest first */
    for (int i = 0; key->names[i]; i++) {
        int d = spec_edit_distance(s, key->names[i]);
        if (d < best) {
            best = d;
            close = key->names[i];
        }
    }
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
        spec_format_double(key->min, lo, sizeof lo);
        spec_format_double(key->max, hi, sizeof hi);
    }
    diag_add(diag, v->file, v->line, v->col, "%s = %s is out of range: must be in %s%s, %s%s",
             key->path, spec_excerpt(v->items[0], shown), key->min_open ? "(" : "[", lo, hi,
             key->max_open ? ")" : "]");
    return -1;
}

static void apply_scalar(const spec_key *key, const spec_value *v, neatm_spec *spec,
                         neatm_diag *diag)
{
    char *slot = (char *)spec + key->offset;
    const char *s = v->items[0];
    char err[256], shown[SPEC_EXCERPT_SIZE];
    spec_excerpt(s, shown);
    double x;
    switch (key->type) {
    case SPEC_INT:
        if (spec_parse_number(s, &x, err, sizeof err)) {
            diag_add(diag, v->file, v->line, v->col, "%s expects an integer, got '%s' (%s)",
                     key->path, shown, err);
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
        if (spec_parse_number(s, &x, err, sizeof err)) {
            diag_add(diag, v->file, v->line, v->col, "%s expects a number, got '%s' (%s)",
                     key->path, shown, err);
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
        if (spec_parse_dist(s, (neatm_dist *)slot, err, sizeof err))
            diag_add(diag, v->file, v->line, v->col, "%s: %s, got '%s'", key->path, err, shown);
        return;
    case SPEC_METHODS:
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
        const spec_value *v = where->locate(where->ctx, spec_schema_find(keys[i]));
        if (v) {
            diag_add(diag, v->file, v->line, v->col, "%s", msg);
            return;
        }
    }
    diag_add(diag, where->file, 1, 1, "%s", msg);
}

void spec_schema_check(const neatm_spec *spec, const spec_where *where, neatm_diag *diag)
{
    static const char *const method_keys[] = {"methods", "task", NULL};
    static const char *const sensor_keys[] = {"neatm.start_ir", "neatm.start_ultrasonic",
                                              "neatm.max_sensors", NULL};
    static const char *const limit_keys[] = {"neatm.fov_min", "neatm.fov_max",
                                             "neatm.range_min", "neatm.range_max", NULL};
    static const char *const weight_keys[] = {"neat.weight_min", "neat.weight_max", NULL};
    for (int m = 0; m < spec->n_methods; m++)
        if (spec->methods[m] == NEATM_METHOD_NEATM && spec->task != NEATM_TASK_GATHERING)
            report_keys(where, method_keys, diag,
                        "method neatm needs a body: use task: gathering");
    const neatm_morph_def *n = &spec->neatm;
    if (n->start_sensors[0] + n->start_sensors[1] < 1 ||
        n->start_sensors[0] + n->start_sensors[1] > n->max_sensors)
        report_keys(where, sensor_keys, diag,
                    "neatm.start_ir + neatm.start_ultrasonic must be 1 to neatm.max_sensors (%d)",
                    n->max_sensors);
    if (n->fov_min > n->fov_max || n->range_min > n->range_max)
        report_keys(where, limit_keys, diag,
                    "neatm FOV and range limits: min must not exceed max");
    if (spec->neat.weight_min >= spec->neat.weight_max)
        report_keys(where, weight_keys, diag,
                    "neat.weight_min (%g) must be below neat.weight_max (%g)",
                    spec->neat.weight_min, spec->neat.weight_max);
    /* The rules between sim fields (each key alone is in range by now). */
    static const char *const sim_keys[] = {"sim.robot_diameter", "sim.robots", NULL};
    char reason[256];
    if (neatm_sim_def_check(&spec->sim, reason, sizeof reason))
        report_keys(where, sim_keys, diag, "sim: %s", reason);
}

static void format_value(const spec_key *key, const neatm_spec *spec, char *buf, size_t size)
{
    const char *slot = (const char *)spec + key->offset;
    switch (key->type) {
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
    case SPEC_METHODS: {
        size_t n = (size_t)snprintf(buf, size, "[");
        for (int i = 0; i < spec->n_methods && n < size; i++)
            n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? ", " : "",
                                  key->names[spec->methods[i]]);
        if (n < size)
            snprintf(buf + n, size - n, "]");
        return;
    }
    }
}

void neatm_spec_write(const neatm_spec *spec, FILE *out)
{
    const char *open = ""; /* the section currently open, "" at top level */
    size_t open_len = 0;
    for (int i = 0; i < N_KEYS; i++) {
        const char *path = schema[i].path;
        const char *dot = strrchr(path, '.');
        size_t section_len = dot ? (size_t)(dot - path) : 0;
        if (section_len != open_len || strncmp(path, open, section_len) != 0) {
            if (section_len > 0)
                fprintf(out, "%.*s:\n", (int)section_len, path);
            open = path;
            open_len = section_len;
        }
        char value[256];
        format_value(&schema[i], spec, value, sizeof value);
        fprintf(out, "%s%s: %s\n", section_len ? "  " : "", dot ? dot + 1 : path, value);
    }
}

int neatm_spec_diff(const neatm_spec *a, const neatm_spec *b, const char *const *ignore,
                    char *out, size_t out_size)
{
    int n = 0;
    out[0] = '\0';
    for (int i = 0; i < N_KEYS; i++) {
        int skip = 0;
        for (int k = 0; ignore && ignore[k]; k++)
            skip |= strcmp(ignore[k], schema[i].path) == 0;
        char va[256], vb[256];
        format_value(&schema[i], a, va, sizeof va);
        format_value(&schema[i], b, vb, sizeof vb);
        if (skip || strcmp(va, vb) == 0)
            continue;
        size_t used = strlen(out);
        snprintf(out + used, out_size - used, "%s%s: %s -> %s", n ? ", " : "", schema[i].path,
                 va, vb);
        n++;
    }
    return n;
}
