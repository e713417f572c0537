#include "helpers.h"
#include "spec_internal.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

static char *dir;

static void setup(void)
{
    dir = make_temp_dir();
}

static void teardown(void)
{
    remove_tree(dir); /* some tests write specs of megabytes */
    free(dir);
}

static char *spec_file(const char *name, const char *text)
{
    char *path = malloc(strlen(dir) + strlen(name) + 2);
    sprintf(path, "%s/%s", dir, name);
    write_text(path, text);
    return path;
}

/* Load text as a spec; returns the diagnostics (count 0 on success). */
static neatm_diag load(const char *text, neatm_spec *out)
{
    char *path = spec_file("t.spec", text);
    neatm_diag diag = {0};
    neatm_spec spec;
    neatm_spec_load(path, NULL, 0, out ? out : &spec, &diag);
    free(path);
    return diag;
}

/* The single error of text must start with t.spec:LINE:COL and contain words. */
static void expect_error(const char *text, int line, int col, const char *words)
{
    neatm_diag d = load(text, NULL);
    ck_assert_msg(d.count == 1, "expected one error, got %d for:\n%s", d.count, text);
    char prefix[64];
    snprintf(prefix, sizeof prefix, "t.spec:%d:%d: ", line, col);
    const char *msg = status_text(&d.records[0]);
    const char *at = strstr(msg, "t.spec:");
    ck_assert_msg(at && strncmp(at, prefix, strlen(prefix)) == 0, "got '%s', want '%s...'", msg,
                  prefix);
    ck_assert_msg(strstr(msg, words) != NULL, "'%s' lacks '%s'", msg, words);
    neatm_diag_free(&d);
}

START_TEST(numbers_take_pi_degrees_and_arithmetic)
{
    neatm_status err = {0};
    double v;
    ck_assert_int_eq(spec_parse_number("pi/2", &v, &err), 0);
    ck_assert_double_eq_tol(v, M_PI / 2, 1e-15);
    ck_assert_int_eq(spec_parse_number("-pi", &v, &err), 0);
    ck_assert_double_eq_tol(v, -M_PI, 1e-15);
    ck_assert_int_eq(spec_parse_number("40deg", &v, &err), 0);
    ck_assert_double_eq_tol(v, 40 * M_PI / 180, 1e-15);
    ck_assert_int_eq(spec_parse_number("2 * (1 + 0.5) - 1e-1", &v, &err), 0);
    ck_assert_double_eq_tol(v, 2.9, 1e-15);
    ck_assert_int_eq(spec_parse_number("-90deg", &v, &err), 0);
    ck_assert_double_eq_tol(v, -M_PI / 2, 1e-15);
    ck_assert_int_ne(spec_parse_number("pie", &v, &err), 0);
    ck_assert_int_ne(spec_parse_number("1/0", &v, &err), 0);
    ck_assert_int_ne(spec_parse_number("0x10", &v, &err), 0);
    ck_assert_int_ne(spec_parse_number("nan", &v, &err), 0);
    ck_assert_int_ne(spec_parse_number("(1", &v, &err), 0);
    ck_assert_int_ne(spec_parse_number("", &v, &err), 0);
}
END_TEST

START_TEST(distributions_parse_and_format_back)
{
    neatm_status err = {0};
    char text[64];
    neatm_dist d;
    ck_assert_int_eq(spec_parse_dist("cauchy(0, 5)", &d, &err), 0);
    ck_assert_int_eq(d.kind, NEATM_DIST_CAUCHY);
    ck_assert_double_eq(d.b, 5);
    ck_assert_int_eq(spec_parse_dist("gaussian(0, pi/4)", &d, &err), 0);
    ck_assert_double_eq_tol(d.b, M_PI / 4, 1e-15);
    ck_assert_int_eq(spec_parse_dist("uniform(-1, 1)", &d, &err), 0);
    spec_format_dist(&d, text, sizeof text);
    ck_assert_str_eq(text, "uniform(-1, 1)");
    ck_assert_int_ne(spec_parse_dist("gaussian(0, -1)", &d, &err), 0);
    ck_assert_int_ne(spec_parse_dist("uniform(2, 1)", &d, &err), 0);
    ck_assert_int_ne(spec_parse_dist("poisson(1, 2)", &d, &err), 0);
    ck_assert_int_ne(spec_parse_dist("gaussian(1)", &d, &err), 0);
    ck_assert_int_ne(spec_parse_dist("gaussian(1, 2, 3)", &d, &err), 0);
}
END_TEST

START_TEST(values_land_in_the_struct)
{
    neatm_spec s;
    neatm_diag d = load("runs: 7\nseed: 18446744073709551615\nmethods: [neat]\n"
                        "neat:\n  population: 42\n  slope: 2 * 2\n"
                        "  weight_perturb_dist: gaussian(0, 0.2)\n  bias: fixed\n"
                        "stop_when_solved: no\n",
                        &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_int_eq(s.runs, 7);
    ck_assert_uint_eq(s.seed, UINT64_MAX);
    ck_assert_int_eq(s.neat.population, 42);
    ck_assert_double_eq(s.neat.slope, 4.0);
    ck_assert_int_eq(s.neat.weight_perturb_dist.kind, NEATM_DIST_GAUSSIAN);
    ck_assert_int_eq(s.neat.bias, NEATM_BIAS_FIXED);
    ck_assert_int_eq(s.stop_when_solved, 0);
    ck_assert_str_eq(s.name, "t");
    /* An untouched key keeps its default. */
    ck_assert_double_eq(s.neat.c3, neatm_default_neat_def().c3);
    ck_assert_int_eq(s.neat.recurrent, 0);
}
END_TEST

START_TEST(the_pole_tasks_and_recurrent_networks_are_spec_keys)
{
    neatm_spec s;
    neatm_diag d = load("task: pole_nonmarkov\nneat:\n  recurrent: true\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_ptr_eq(s.task, neatm_task_find("pole_nonmarkov"));
    ck_assert_str_eq(neatm_spec_task_name(&s), "pole_nonmarkov");
    ck_assert_int_eq(s.neat.recurrent, 1);
    d = load("task: pole_markov\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_str_eq(neatm_spec_task_name(&s), "pole_markov");
}
END_TEST

START_TEST(yaml_syntax_error_has_line_and_column)
{
    expect_error("runs: 3\nneat:\n  population: [1, 2\n", 4, 1, "YAML syntax error");
    expect_error("runs: 3\n  bad: indent\n", 2, 6, "YAML syntax error");
}
END_TEST

START_TEST(unknown_key_is_reported_with_a_suggestion)
{
    expect_error("runs: 3\nneat:\n  popluation: 150\n", 3, 3,
                 "unknown key 'neat.popluation' (did you mean 'neat.population'?)");
    expect_error("generatoins: 3\n", 1, 1, "did you mean 'generations'");
    expect_error("zzzzzzzzzzzz: 1\n", 1, 1, "unknown key 'zzzzzzzzzzzz'");
}
END_TEST

START_TEST(wrong_type_is_reported_at_the_value)
{
    expect_error("runs: three\n", 1, 7, "runs expects an integer, got 'three'");
    expect_error("runs: 2.5\n", 1, 7, "expects an integer");
    expect_error("neat:\n  c1: [1, 2]\n", 2, 7, "neat.c1 expects a number, got a list");
    expect_error("neat: 5\n", 1, 7, "'neat' is a section");
    expect_error("runs:\n  a: 1\n", 2, 3, "runs expects a value, got a mapping");
    expect_error("neat:\n  weight_init: normal(0, 1)\n", 2, 16, "unknown distribution");
    expect_error("stop_when_solved: maybe\n", 1, 19, "true or false");
    expect_error("methods: [neat, neet]\n", 1, 10, "did you mean 'neat'");
}
END_TEST

START_TEST(out_of_range_is_reported_at_the_value)
{
    expect_error("neat:\n  population: 1\n", 2, 15, "out of range");
    expect_error("neat:\n  add_node: 1.5\n", 2, 13, "neat.add_node = 1.5 is out of range: must be in [0, 1]");
    expect_error("neat:\n  survival_threshold: 0\n", 2, 23, "(0, 1]");
    expect_error("seed: -1\n", 1, 7, "non-negative");
}
END_TEST

START_TEST(energy_keys_set_the_battery_and_are_bounded)
{
    neatm_spec s;
    neatm_diag d = load("task: gathering\nenergy:\n  capacity: 5000\n  per_sensor: 0.5\n"
                        "  per_range: 2\n  per_fov: 0.25\n",
                        &s);
    ck_assert_int_eq(d.count, 0);
    const neatm_sim_def *sim = &neatm_gathering_of(&s)->sim;
    ck_assert_double_eq(sim->energy_capacity, 5000);
    ck_assert_double_eq(sim->energy_per_sensor, 0.5);
    ck_assert_double_eq(sim->energy_per_range, 2);
    ck_assert_double_eq(sim->energy_per_fov, 0.25);
    expect_error("task: gathering\nenergy:\n  capacity: -1\n", 3, 13,
                 "energy.capacity = -1 is out of range");
    expect_error("task: gathering\nenergy:\n  per_fov: 2e6\n", 3, 12, "out of range");
    expect_error("task: gathering\nenergy:\n  per_sensr: 1\n", 3, 3,
                 "did you mean 'energy.per_sensor'");
}
END_TEST

START_TEST(every_error_is_reported_at_once)
{
    neatm_diag d = load("runs: x\nneat:\n  popluation: 1\n  c1: -1\ngenerations: 0\n", NULL);
    ck_assert_int_eq(d.count, 4);
    neatm_diag_free(&d);
}
END_TEST

START_TEST(includes_merge_and_override)
{
    char *base = spec_file("base.spec", "runs: 4\nneat:\n  population: 80\n  c1: 2.0\n");
    (void)base;
    neatm_spec s;
    neatm_diag d = load("include: base.spec\nneat:\n  c1: 3.0\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_int_eq(s.runs, 4);              /* from the include */
    ck_assert_int_eq(s.neat.population, 80);  /* sibling key kept: a deep merge */
    ck_assert_double_eq(s.neat.c1, 3.0);      /* overridden */
    free(base);
}
END_TEST

START_TEST(missing_and_cyclic_includes_are_errors)
{
    expect_error("runs: 2\ninclude: nowhere.spec\n", 2, 10, "cannot include 'nowhere.spec'");
    char *a = spec_file("a.spec", "include: t.spec\n");
    neatm_diag d = load("include: a.spec\n", NULL);
    ck_assert_int_eq(d.count, 1);
    ck_assert_ptr_nonnull(strstr(status_text(&d.records[0]), "include cycle"));
    ck_assert_ptr_nonnull(strstr(status_text(&d.records[0]), "a.spec:1:10:"));
    neatm_diag_free(&d);
    free(a);
}
END_TEST

START_TEST(overrides_apply_last_and_are_checked)
{
    char *path = spec_file("t.spec", "runs: 2\n");
    const char *good[] = {"runs=5", "neat.population=200", "methods=[neat]"};
    neatm_spec s;
    neatm_diag d = {0};
    ck_assert_int_eq(neatm_spec_load(path, good, 3, &s, &d), 0);
    ck_assert_int_eq(s.runs, 5);
    ck_assert_int_eq(s.neat.population, 200);
    const char *bad[] = {"neat.populaton=3", "runs=abc", "noequals"};
    ck_assert_int_eq(neatm_spec_load(path, bad, 3, &s, &d), -1);
    ck_assert_int_eq(d.count, 3);
    int suggestion = 0, located = 0, shape = 0;
    for (int i = 0; i < d.count; i++) {
        suggestion |= strstr(status_text(&d.records[i]), "did you mean 'neat.population'") != NULL;
        located |= strstr(status_text(&d.records[i]), "--set:1:6: runs expects an integer") != NULL;
        shape |= strstr(status_text(&d.records[i]), "expected KEY=VALUE, got 'noequals'") != NULL;
    }
    ck_assert(suggestion && located && shape);
    neatm_diag_free(&d);
    free(path);
}
END_TEST

START_TEST(show_output_loads_back_to_the_same_spec)
{
    neatm_spec s;
    neatm_diag d = load("runs: 3\nneat:\n  slope: pi\n  weight_init: cauchy(0.1, 1/3)\n", &s);
    ck_assert_int_eq(d.count, 0);
    char *path = spec_file("shown.spec", "");
    FILE *f = fopen(path, "w");
    neatm_spec_write(&s, f);
    fclose(f);
    neatm_spec back;
    neatm_diag d2 = {0};
    ck_assert_int_eq(neatm_spec_load(path, NULL, 0, &back, &d2), 0);
    /* Same text out, and the values that went through formatting are bit-identical. */
    char *first = read_text(path);
    f = fopen(path, "w");
    neatm_spec_write(&back, f);
    fclose(f);
    char *second = read_text(path);
    ck_assert_str_eq(first, second);
    ck_assert(back.neat.slope == s.neat.slope);
    ck_assert(back.neat.weight_init.b == s.neat.weight_init.b);
    ck_assert_int_eq(back.runs, 3);
    free(first);
    free(second);
    free(path);
}
END_TEST

/* text repeated n times, then tail: a spec or value too big to write out by hand. */
static char *repeated(const char *head, const char *text, int n, const char *tail)
{
    size_t h = strlen(head), t = strlen(text);
    char *s = malloc(h + t * (size_t)n + strlen(tail) + 1);
    strcpy(s, head);
    for (int i = 0; i < n; i++)
        memcpy(s + h + t * (size_t)i, text, t);
    strcpy(s + h + t * (size_t)n, tail);
    return s;
}

/* The message of d that contains words, or NULL. */
static const char *message_with(const neatm_diag *d, const char *words)
{
    for (int i = 0; i < d->count; i++)
        if (strstr(status_text(&d->records[i]), words))
            return status_text(&d->records[i]);
    return NULL;
}

START_TEST(deep_expressions_are_refused_not_a_stack_overflow)
{
    neatm_status err = {0};
    double v;
    /* 64 levels of signs or parentheses are fine, the 65th is refused. */
    char *signs = repeated("", "-", 64, "1");
    ck_assert_int_eq(spec_parse_number(signs, &v, &err), 0);
    ck_assert_double_eq(v, 1.0);
    free(signs);
    char *open = repeated("", "(", 64, "2"), *both = repeated(open, ")", 64, "");
    ck_assert_int_eq(spec_parse_number(both, &v, &err), 0);
    ck_assert_double_eq(v, 2.0);
    free(open);
    free(both);
    char *deeper = repeated("", "(-", 33, "1");
    ck_assert_int_ne(spec_parse_number(deeper, &v, &err), 0);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "nested deeper than 64 levels"));
    free(deeper);
    /* A million of either once overflowed the stack. */
    const char *starts[] = {"-", "(", "+"};
    for (int i = 0; i < 3; i++) {
        char *deep = repeated("", starts[i], 1000000, "1");
        ck_assert_int_ne(spec_parse_number(deep, &v, &err), 0);
        ck_assert_ptr_nonnull(strstr(status_text(&err), "nested deeper than 64 levels"));
        ck_assert_int_ne(spec_parse_dist(deep, &(neatm_dist){0}, &err), 0);
        free(deep);
    }
    /* Through --set, as the command line gives it: one message, at the value. */
    char *path = spec_file("t.spec", "runs: 2\n");
    char *set = repeated("neat.c1=", "-", 130000, "1");
    const char *overrides[] = {set};
    neatm_spec s;
    neatm_diag d = {0};
    ck_assert_int_eq(neatm_spec_load(path, overrides, 1, &s, &d), -1);
    ck_assert_int_eq(d.count, 1);
    ck_assert_msg(strncmp(status_text(&d.records[0]), "--set:1:9: neat.c1 expects a number",
                          35) == 0 &&
                      strstr(status_text(&d.records[0]),
                             "(expression nested deeper than 64 levels") &&
                      strlen(status_text(&d.records[0])) < 200,
                  "got '%.300s'", status_text(&d.records[0]));
    neatm_diag_free(&d);
    free(set);
    free(path);
}
END_TEST

START_TEST(deep_yaml_is_refused_at_its_place)
{
    /* The root mapping is one level: the 64th '[' (column 6 + 63) is the 65th. */
    char *open = repeated("runs: ", "[", 100000, "1"), *text = repeated(open, "]", 100000, "\n");
    expect_error(text, 1, 70, "YAML nested deeper than 64 levels");
    free(open);
    free(text);
    char *block = repeated("neat:\n", "- ", 100, "1\n");
    expect_error(block, 2, 127, "YAML nested deeper than 64 levels");
    free(block);
    /* In a --set value the value itself is the root: the 65th '[' is at 6 + 64. */
    char *path = spec_file("t.spec", "runs: 2\n");
    char *set = repeated("runs=", "[", 100000, "");
    const char *overrides[] = {set};
    neatm_spec s;
    neatm_diag d = {0};
    ck_assert_int_eq(neatm_spec_load(path, overrides, 1, &s, &d), -1);
    ck_assert_int_eq(d.count, 1);
    ck_assert_msg(strstr(status_text(&d.records[0]),
                         "--set:1:70: runs: YAML nested deeper than 64"),
                  "got '%s'", status_text(&d.records[0]));
    neatm_diag_free(&d);
    free(set);
    free(path);
}
END_TEST

START_TEST(many_unknown_keys_cost_n_log_n_and_few_messages)
{
    /* The duplicate check sorts a mapping's keys: n log n comparisons, not n^2 / 2. */
    enum { N = 20000 };
    char *text = malloc((size_t)N * 16);
    size_t len = 0;
    for (int i = 0; i < N; i++)
        len += (size_t)sprintf(text + len, "k%d: 1\n", i);
    unsigned long long before = spec_load_key_comparisons();
    neatm_diag d = load(text, NULL);
    unsigned long long made = spec_load_key_comparisons() - before;
    ck_assert_msg(made < 20ull * N, "%llu comparisons for %d keys", made, N); /* log2 N ~ 14 */
    /* The first NEATM_DIAG_MAX_MESSAGES are kept, every other one counted. */
    ck_assert_int_eq(d.count, NEATM_DIAG_MAX_MESSAGES);
    ck_assert_int_eq(d.count + d.omitted, N);
    ck_assert_ptr_nonnull(strstr(status_text(&d.records[0]), "t.spec:1:1: unknown key 'k0'"));
    neatm_diag_free(&d);
    free(text);
    /* 200,000 took minutes; the test's timeout is the watchdog. */
    enum { BIG = 200000 };
    text = malloc((size_t)BIG * 16);
    len = 0;
    for (int i = 0; i < BIG; i++)
        len += (size_t)sprintf(text + len, "neat.k%d: 1\n", i);
    d = load(text, NULL);
    ck_assert_int_eq(d.count, NEATM_DIAG_MAX_MESSAGES);
    ck_assert_int_eq(d.count + d.omitted, BIG);
    neatm_diag_free(&d);
    free(text);
}
END_TEST

START_TEST(duplicate_keys_are_found_in_any_order)
{
    expect_error("runs: 1\nseed: 2\nruns: 3\n", 3, 1, "duplicate key 'runs'");
    expect_error("neat:\n  c2: 1\n  c1: 2\n  c2: 3\n", 4, 3, "duplicate key 'neat.c2'");
    neatm_diag d = load("zz: 1\naa: 2\nzz: 3\nzz: 4\n", NULL);
    ck_assert_int_eq(d.count, 4);
    ck_assert_ptr_nonnull(message_with(&d, "t.spec:3:1: duplicate key 'zz'"));
    ck_assert_ptr_nonnull(message_with(&d, "t.spec:4:1: duplicate key 'zz'"));
    neatm_diag_free(&d);
}
END_TEST

START_TEST(anchors_are_capped_and_one_document_read)
{
    neatm_spec s;
    neatm_diag d = load("neat:\n  c1: &c 2\n  c2: *c\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_double_eq(s.neat.c2, 2.0);
    char *text = malloc(1001 * 24);
    size_t len = 0;
    for (int i = 0; i < 1001; i++)
        len += (size_t)sprintf(text + len, "k%d: &a%d 1\n", i, i);
    expect_error(text, 1001, 8, "more than 1000 YAML anchors and aliases");
    free(text);
    /* A second document used to be ignored without a word. */
    expect_error("runs: 1\n---\nruns: 2\n", 2, 1, "a second YAML document");
}
END_TEST

START_TEST(includes_cannot_multiply_the_files_read)
{
    /* f0 includes f1 ten times, f1 includes f2 ten times...: no cycle, 10^4 files. */
    char name[32], text[256];
    for (int level = 0; level < 4; level++) {
        snprintf(text, sizeof text, "include: [");
        for (int k = 0; k < 10; k++)
            snprintf(text + strlen(text), sizeof text - strlen(text), "%sf%d.spec", k ? ", " : "",
                     level + 1);
        strcat(text, "]\n");
        snprintf(name, sizeof name, "f%d.spec", level);
        free(spec_file(name, text));
    }
    free(spec_file("f4.spec", "runs: 2\n"));
    neatm_diag d = load("include: f0.spec\n", NULL);
    ck_assert_int_eq(d.count, 1);
    ck_assert_msg(strstr(status_text(&d.records[0]),
                         "cannot include 'f4.spec': a spec may read at most 1000"),
                  "got '%s'", status_text(&d.records[0]));
    ck_assert_ptr_nonnull(strstr(status_text(&d.records[0]), "f3.spec:1:10:"));
    neatm_diag_free(&d);
}
END_TEST

START_TEST(limits_admit_only_what_can_run)
{
    /* generations: 1e9 validated, then asked for 152 GB of rows up front. */
    expect_error("generations: 1e9\n", 1, 14, "generations = 1e9 is out of range: must be in [1, 100000]");
    expect_error("neat:\n  population: 1000000\n", 2, 15, "[2, 100000]");
    expect_error("task: gathering\nepochs: 101\n", 2, 9, "[1, 100]");
    expect_error("task: gathering\nsim:\n  steps: 1e9\n", 3, 10, "[1, 1000000]");
    expect_error("task: gathering\nsim:\n  robots: 100000\n", 3, 11, "[0, 10000]");
    expect_error("task: gathering\nsim:\n  large_blocks: 100000\n", 3, 17, "[0, 10000]");
    expect_error("task: gathering\nsim:\n  wait_for_help: 1e9\n", 3, 18, "[-1, 1000000]");
    neatm_spec s;
    neatm_diag d = load("task: gathering\ngenerations: 100000\nepochs: 100\nneat:\n  population: 100000\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_int_eq(s.generations, 100000);
}
END_TEST

START_TEST(checks_of_several_keys_point_at_one_of_them)
{
    expect_error("runs: 2\nneat:\n  weight_min: 3\n  weight_max: 2\n", 3, 15,
                 "neat.weight_min (3) must be below neat.weight_max (2)");
    expect_error("runs: 2\nmethods: [neat, neatm]\n", 2, 10, "method neatm needs a body");
    expect_error("task: gathering\nneatm:\n  max_sensors: 2\n  start_ir: 3\n", 4, 13, "neatm.start_ir +");
}
END_TEST

START_TEST(the_variation_keys_land_in_the_defs_and_bad_values_are_refused)
{
    /* The authors' scheme as spec keys: neat.* for NEAT, neatm.* in place of them for NEAT-M
     * (gathering), and each bad value refused, naming its key. */
    neatm_spec s;
    neatm_diag d = load("task: gathering\nmethods: [neatm, neat]\nstop_at_fitness: 0.9167\n"
                        "neat:\n  variation: one_operator\n  weight_mutation_scope: gene\n"
                        "  rate_crossover: 0.5\n  rate_add_node: 0.25\n"
                        "neatm:\n  rate_crossover: 0.32\n  rate_add_node: 0.05\n"
                        "  weight_proportion: 0.004\n  rate_number: 0.07\n"
                        "  remove_sensor: unlinked\n  new_sensor_linked: true\n",
                        &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_double_eq(s.stop_at_fitness, 0.9167);
    neatm_neat_def neatm = neatm_experiment_def(&s, NEATM_METHOD_NEATM);
    neatm_neat_def neat = neatm_experiment_def(&s, NEATM_METHOD_NEAT);
    ck_assert_int_eq(neatm.variation, NEATM_VARIATION_ONE_OPERATOR);
    ck_assert_int_eq(neat.weight_mutation_scope, NEATM_WEIGHT_SCOPE_GENE);
    ck_assert_double_eq(neat.rate_crossover, 0.5);
    ck_assert_double_eq(neat.rate_add_node, 0.25);
    ck_assert_double_eq(neat.weight_proportion, 0.02);
    ck_assert_double_eq(neatm.rate_crossover, 0.32);
    ck_assert_double_eq(neatm.rate_add_node, 0.05);
    ck_assert_double_eq(neatm.rate_weights, 0.375);
    ck_assert_double_eq(neatm.weight_proportion, 0.004);
    ck_assert_double_eq(neatm.morph.rate_number, 0.07);
    ck_assert_int_eq(neatm.morph.remove_sensor, NEATM_REMOVE_SENSOR_UNLINKED);
    ck_assert_int_eq(neatm.morph.new_sensor_linked, 1);
    ck_assert_int_eq(neatm_neat_def_check(&neatm, NULL), 0);
    ck_assert_int_eq(neatm_neat_def_check(&neat, NULL), 0);
    /* The defaults: today's scheme. */
    neatm_spec dflt = neatm_default_spec();
    ck_assert_int_eq(dflt.neat.variation, NEATM_VARIATION_INDEPENDENT);
    ck_assert_int_eq(dflt.neat.weight_mutation_scope, NEATM_WEIGHT_SCOPE_CHILD);
    ck_assert_double_eq(dflt.stop_at_fitness, 0.0);

    expect_error("neat:\n  variation: one\n", 2, 14, "not a valid value for neat.variation");
    expect_error("neat:\n  weight_mutation_scope: all\n", 2, 26,
                 "not a valid value for neat.weight_mutation_scope");
    expect_error("neat:\n  rate_weights: 1.5\n", 2, 17, "neat.rate_weights = 1.5 is out of range");
    expect_error("neat:\n  weight_proportion: -0.1\n", 2, 22, "neat.weight_proportion");
    expect_error("stop_at_fitness: -1\n", 1, 18, "stop_at_fitness = -1 is out of range");
    expect_error("task: gathering\nneatm:\n  remove_sensor: never\n", 3, 18,
                 "not a valid value for neatm.remove_sensor");
    expect_error("task: gathering\nneatm:\n  rate_position: 2\n", 3, 18, "neatm.rate_position");
    expect_error("neat:\n  variation: one_operator\n  rate_crossover: 0\n  rate_weights: 0\n"
                 "  rate_add_node: 0\n  rate_add_link: 0\n  rate_remove_link: 0\n",
                 2, 14, "every operator rate of method neat is 0");
    expect_error("task: gathering\nmethods: [neatm]\nneat:\n  variation: one_operator\n"
                 "neatm:\n  rate_crossover: 0\n  rate_weights: 0\n  rate_add_node: 0\n"
                 "  rate_add_link: 0\n  rate_remove_link: 0\n  rate_position: 0\n"
                 "  rate_fov_range: 0\n  rate_number: 0\n",
                 4, 14, "set one of neatm.rate_* above 0");
}
END_TEST

START_TEST(tasks_are_named_and_own_their_keys)
{
    /* An unknown task is an error naming the known ones (it used to become XOR). */
    expect_error("task: gatherin\n", 1, 7, "did you mean 'gathering'? expected one of: xor, "
                                            "gathering");
    expect_error("task: pole_balancing_9\n", 1, 7, "expected one of: xor, gathering");
    /* A task's keys belong to it: with another task they are an error at their place. */
    expect_error("runs: 2\nsim:\n  steps: 10\n", 3, 10,
                 "sim.steps is a key of task gathering, and this spec's task is xor");
    /* With a wrong task, its keys cannot be judged: one error, not one per key. */
    expect_error("task: bogus\nepochs: 3\n", 1, 7, "not a valid value for task");
    /* The task key may come after the task's keys, and from an include. */
    neatm_spec s;
    char *base = spec_file("base.spec", "task: gathering\n");
    neatm_diag d = load("epochs: 3\ninclude: base.spec\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_str_eq(s.task->name, "gathering");
    ck_assert_int_eq(neatm_gathering_of(&s)->epochs, 3);
    ck_assert_int_eq(neatm_gathering_of(&s)->sim.steps, neatm_default_sim_def().steps);
    neatm_diag_free(&d);
    free(base);
}
END_TEST

static neatm_eval evaluate_nothing(void *ctx, neatm_network *net, const neatm_genome *g,
                                   neatm_trial *trial)
{
    (void)ctx, (void)net, (void)g, (void)trial;
    neatm_eval e = {0, 0, 0};
    return e;
}

START_TEST(registering_a_task_checks_it)
{
    typedef struct { int depth; } own_params;
    static const neatm_param own_keys[] = {
        {"own.depth", NEATM_PARAM_INT, offsetof(own_params, depth), 1, 9, 0, 0, NULL, ""}};
    static const neatm_param outside[] = {
        {"own.depth", NEATM_PARAM_DOUBLE, 2, 1, 9, 0, 0, NULL, ""}};
    static const neatm_param core[] = {{"neat.c1", NEATM_PARAM_INT, 0, 1, 9, 0, 0, NULL, ""}};
    neatm_status err = {0};
    static neatm_task t; /* the registry keeps the pointer: it must outlive the test */
    t.name = "own_for_spec_test";
    t.n_inputs = t.n_outputs = 1;
    t.evaluate = evaluate_nothing;
    /* A struct of another neatm's task.h: refused by its size or version, saying both. */
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err),
                                 "task own_for_spec_test: its struct is 0 bytes, "
                                      "version 0, but this neatm"));
    ck_assert_ptr_nonnull(strstr(status_text(&err), "version 2: build it against"));
    t.struct_size = sizeof t;
    t.version = NEATM_TASK_VERSION + 1;
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "version 3, but"));
    t.struct_size = sizeof t - sizeof(void *);
    t.version = NEATM_TASK_VERSION;
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "bytes, version 2, but"));
    t.struct_size = sizeof t;
    ck_assert_ptr_null(neatm_task_find("own_for_spec_test"));
    t.name = "xor";
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "registered already"));
    t.name = "bad name";
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    t.name = "own_for_spec_test";
    t.params_size = sizeof(own_params);
    t.params = outside;
    t.n_params = 1;
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "outside"));
    t.params = core;
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "spec's own"));
    t.params = own_keys;
    t.evaluate = NULL;
    ck_assert_int_eq(neatm_task_register(&t, &err), -1);
    t.evaluate = evaluate_nothing;
    ck_assert_int_eq(neatm_task_register(&t, &err), 0);
    ck_assert_ptr_eq(neatm_task_find("own_for_spec_test"), &t);
    /* Its keys load, with its limits; and show writes them back. */
    neatm_spec s;
    neatm_diag d = load("task: own_for_spec_test\nown:\n  depth: 4\n", &s);
    ck_assert_int_eq(d.count, 0);
    ck_assert_int_eq(((const own_params *)neatm_spec_params_const(&s))->depth, 4);
    expect_error("task: own_for_spec_test\nown:\n  depth: 10\n", 3, 10, "[1, 9]");
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    neatm_spec_write(&s, mem);
    fclose(mem);
    ck_assert_ptr_nonnull(strstr(text, "task: own_for_spec_test\n"));
    ck_assert_ptr_nonnull(strstr(text, "own:\n  depth: 4\n"));
    free(text);
}
END_TEST

START_TEST(set_values_are_reported_at_their_column)
{
    char *path = spec_file("t.spec", "runs: 2\n");
    const char *bad[] = {"methods=[neat, [a]]", "runs={a: 1}"};
    neatm_spec s;
    neatm_diag d = {0};
    ck_assert_int_eq(neatm_spec_load(path, bad, 2, &s, &d), -1);
    ck_assert_int_eq(d.count, 2);
    /* Columns of the argument, not of the value alone. */
    ck_assert_ptr_nonnull(message_with(&d, "--set:1:16: methods: list items must be plain"));
    ck_assert_ptr_nonnull(message_with(&d, "--set:1:6: runs expects a value, got a mapping"));
    neatm_diag_free(&d);
    free(path);
}
END_TEST

START_TEST(a_huge_value_is_quoted_short)
{
    char *text = repeated("runs: ", "x", 5000, "\n");
    expect_error(text, 1, 7, "...' (expected a number)");
    neatm_diag d = load(text, NULL);
    ck_assert_int_lt((int)strlen(status_text(&d.records[0])), 200);
    neatm_diag_free(&d);
    free(text);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("spec");
    TCase *tc = tcase_create("spec");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_add_test(tc, numbers_take_pi_degrees_and_arithmetic);
    tcase_add_test(tc, distributions_parse_and_format_back);
    tcase_add_test(tc, values_land_in_the_struct);
    tcase_add_test(tc, the_pole_tasks_and_recurrent_networks_are_spec_keys);
    tcase_add_test(tc, yaml_syntax_error_has_line_and_column);
    tcase_add_test(tc, unknown_key_is_reported_with_a_suggestion);
    tcase_add_test(tc, wrong_type_is_reported_at_the_value);
    tcase_add_test(tc, out_of_range_is_reported_at_the_value);
    tcase_add_test(tc, every_error_is_reported_at_once);
    tcase_add_test(tc, energy_keys_set_the_battery_and_are_bounded);
    tcase_add_test(tc, includes_merge_and_override);
    tcase_add_test(tc, missing_and_cyclic_includes_are_errors);
    tcase_add_test(tc, overrides_apply_last_and_are_checked);
    tcase_add_test(tc, show_output_loads_back_to_the_same_spec);
    tcase_add_test(tc, deep_expressions_are_refused_not_a_stack_overflow);
    tcase_add_test(tc, deep_yaml_is_refused_at_its_place);
    tcase_add_test(tc, many_unknown_keys_cost_n_log_n_and_few_messages);
    tcase_add_test(tc, duplicate_keys_are_found_in_any_order);
    tcase_add_test(tc, anchors_are_capped_and_one_document_read);
    tcase_add_test(tc, includes_cannot_multiply_the_files_read);
    tcase_add_test(tc, limits_admit_only_what_can_run);
    tcase_add_test(tc, checks_of_several_keys_point_at_one_of_them);
    tcase_add_test(tc, the_variation_keys_land_in_the_defs_and_bad_values_are_refused);
    tcase_add_test(tc, tasks_are_named_and_own_their_keys);
    tcase_add_test(tc, registering_a_task_checks_it);
    tcase_add_test(tc, set_values_are_reported_at_their_column);
    tcase_add_test(tc, a_huge_value_is_quoted_short);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
