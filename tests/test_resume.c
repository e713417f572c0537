/* Nothing lost: a run stopped at any generation and resumed ends exactly as one that never
 * stopped; broken checkpoints and changed specs are refused with a reason. */
#include "helpers.h"
#include "util.h"

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct stopper {
    volatile sig_atomic_t flag;
    int at_job, at_generation;
} stopper;

static void stop_at(void *ctx, const neatm_progress *p)
{
    stopper *s = ctx;
    if (p->job == s->at_job && p->generation == s->at_generation)
        s->flag = 1;
}

/* Records where a resumed run picks up: the first progress report it makes. */
typedef struct first_report {
    int seen, job, generation;
} first_report;

static void note_first(void *ctx, const neatm_progress *p)
{
    first_report *f = ctx;
    if (!f->seen) {
        f->seen = 1;
        f->job = p->job;
        f->generation = p->generation;
    }
}

static int resume_watching(const neatm_spec *spec, const char *dir, first_report *f)
{
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.resume = 1;
    opt.progress = note_first;
    opt.progress_ctx = f;
    return neatm_experiment_run(spec, &opt);
}

static neatm_spec xor_spec(void)
{
    neatm_spec spec = neatm_default_spec();
    spec.runs = 2;
    spec.generations = 12;
    spec.stop_when_solved = 0;
    spec.threads = 2;
    spec.seed = 5;
    return spec;
}

static neatm_spec gathering_spec(void)
{
    neatm_spec spec = tiny_gathering_spec(10, 2, 150);
    spec.runs = 2;
    spec.generations = 4;
    spec.threads = 2;
    spec.seed = 5;
    return spec;
}

static int run(const neatm_spec *spec, const char *dir, stopper *s, int resume, char *message)
{
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.resume = resume;
    neatm_status status = {0};
    opt.status = &status;
    if (s) {
        opt.stop = &s->flag;
        opt.progress = stop_at;
        opt.progress_ctx = s;
    }
    int rc = neatm_experiment_run(spec, &opt);
    snprintf(message, 1024, "%s", status_text(&status));
    return rc;
}

static char *path_in(const char *dir, const char *leaf)
{
    char *p = malloc(strlen(dir) + strlen(leaf) + 2);
    sprintf(p, "%s/%s", dir, leaf);
    return p;
}

/* run.txt without its timing line. */
static char *record_without_timing(const char *path)
{
    char *text = read_text(path);
    ck_assert_msg(text != NULL, "missing %s", path);
    char *out = malloc(strlen(text) + 1), *w = out;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        /* The timing, and the checksums that cover it (generations.csv's timing columns). */
        if (strncmp(line, "ms_per_generation ", 18) == 0 ||
            strncmp(line, "generations.csv ", 16) == 0 || strncmp(line, "checksum ", 9) == 0)
            continue;
        w += sprintf(w, "%s\n", line);
    }
    free(text);
    return out;
}

static void assert_same_run(const char *a, const char *b, const char *run)
{
    char leaf[128];
    snprintf(leaf, sizeof leaf, "%s/champion.genome", run);
    char *pa = path_in(a, leaf), *pb = path_in(b, leaf);
    char *ga = read_text(pa), *gb = read_text(pb);
    ck_assert_msg(ga && gb, "missing %s", leaf);
    ck_assert_str_eq(ga, gb);
    free(pa);
    free(pb);
    free(ga);
    free(gb);
    snprintf(leaf, sizeof leaf, "%s/generations.csv", run);
    pa = path_in(a, leaf);
    pb = path_in(b, leaf);
    char *csv_a = read_text(pa), *csv_b = read_text(pb);
    ck_assert_msg(csv_a && csv_b, "missing %s", leaf);
    char *ca = without_timing_columns(csv_a), *cb = without_timing_columns(csv_b);
    free(csv_a);
    free(csv_b);
    ck_assert_str_eq(ca, cb);
    snprintf(leaf, sizeof leaf, "%s/species.csv", run); /* every species of every generation */
    char *sa = path_in(a, leaf), *sb = path_in(b, leaf);
    char *species_a = read_text(sa), *species_b = read_text(sb);
    ck_assert_msg(species_a && species_b, "missing %s", leaf);
    ck_assert_msg(strcmp(species_a, species_b) == 0, "%s differs", leaf); /* long: no dump */
    free(sa);
    free(sb);
    free(species_a);
    free(species_b);
    snprintf(leaf, sizeof leaf, "%s/run.txt", run); /* the record, every bit of it */
    char *ra = path_in(a, leaf), *rb = path_in(b, leaf);
    char *ta = record_without_timing(ra), *tb = record_without_timing(rb);
    ck_assert_str_eq(ta, tb);
    free(ra);
    free(rb);
    free(ta);
    free(tb);
    snprintf(leaf, sizeof leaf, "%s/checkpoint", run);
    char *left = path_in(b, leaf);
    ck_assert_msg(access(left, F_OK) != 0, "a finished run keeps its checkpoint");
    free(left);
    free(pa);
    free(pb);
    free(ca);
    free(cb);
}

START_TEST(a_resumed_run_equals_an_uninterrupted_one)
{
    char *root = make_temp_dir(), message[1024];
    char *whole = path_in(root, "whole");
    neatm_spec spec = xor_spec();
    ck_assert_int_eq(run(&spec, whole, NULL, 0, message), NEATM_STATUS_OK);
    /* Stop in the first run at its start, middle and one before its end, and in the second. */
    int points[][2] = {{0, 0}, {0, 5}, {0, 10}, {1, 3}};
    for (int k = 0; k < 4; k++) {
        char leaf[32];
        snprintf(leaf, sizeof leaf, "split%d", k);
        char *split = path_in(root, leaf);
        stopper s = {0, points[k][0], points[k][1]};
        ck_assert_int_eq(run(&spec, split, &s, 0, message), NEATM_STATUS_INTERRUPTED);
        char ck[128];
        snprintf(ck, sizeof ck, "neat/run-%02d/checkpoint", points[k][0]);
        char *checkpoint = path_in(split, ck);
        ck_assert_msg(access(checkpoint, F_OK) == 0, "no checkpoint after a stop");
        free(checkpoint);
        first_report f = {0, 0, 0};
        ck_assert_int_eq(resume_watching(&spec, split, &f), NEATM_STATUS_OK);
        /* It went on from the checkpoint (not from scratch): its first generation is the one
         * after the stop, in the stopped run; finished runs were skipped. */
        ck_assert_int_eq(f.job, points[k][0]);
        ck_assert_int_eq(f.generation, points[k][1] + 1);
        assert_same_run(whole, split, "neat/run-00");
        assert_same_run(whole, split, "neat/run-01");
        free(split);
    }
    free(whole);
    remove_tree(root);
    free(root);
}
END_TEST

/* Column best_fitness (the second) of each row of a run's generations.csv; returns rows. */
static int best_fitness_column(const char *dir, const char *run, double *out, int max)
{
    char leaf[128];
    snprintf(leaf, sizeof leaf, "%s/generations.csv", run);
    char *path = path_in(dir, leaf), *text = read_text(path);
    ck_assert_msg(text != NULL, "missing %s", leaf);
    int n = 0;
    char *line = strchr(text, '\n'); /* past the header */
    while (line && line[1] && n < max) {
        char *comma = strchr(line + 1, ',');
        out[n++] = strtod(comma + 1, NULL);
        line = strchr(line + 1, '\n');
    }
    free(text);
    free(path);
    return n;
}

START_TEST(stop_at_fitness_stops_at_the_first_generation_that_reaches_it_and_resumes)
{
    /* A threshold met first at generation g ends the run after g, with the rows of the
     * unstopped run up to g; stopped before g and resumed, it ends the same. 0 never stops. */
    char *root = make_temp_dir(), message[1024];
    char *whole = path_in(root, "whole"), *stopped = path_in(root, "stopped");
    neatm_spec spec = xor_spec();
    spec.runs = 1;
    ck_assert_int_eq(run(&spec, whole, NULL, 0, message), NEATM_STATUS_OK);
    double best[12];
    ck_assert_int_eq(best_fitness_column(whole, "neat/run-00", best, 12), 12);
    spec.stop_at_fitness = best[7];
    int g = 0;
    while (best[g] < spec.stop_at_fitness)
        g++;
    ck_assert_int_ge(g, 2); /* XOR's best climbs: there is a generation to resume from */
    ck_assert_int_eq(run(&spec, stopped, NULL, 0, message), NEATM_STATUS_OK);
    double got[12];
    ck_assert_int_eq(best_fitness_column(stopped, "neat/run-00", got, 12), g + 1);
    for (int i = 0; i <= g; i++)
        ck_assert_double_eq(got[i], best[i]);

    char *split = path_in(root, "split");
    stopper s = {0, 0, g - 1};
    ck_assert_int_eq(run(&spec, split, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    ck_assert_int_eq(run(&spec, split, NULL, 1, message), NEATM_STATUS_OK);
    assert_same_run(stopped, split, "neat/run-00");
    free(split);
    free(whole);
    free(stopped);
    remove_tree(root);
    free(root);
}
END_TEST

START_TEST(gathering_with_bodies_resumes_exactly)
{
    char *root = make_temp_dir(), message[1024];
    char *whole = path_in(root, "whole"), *split = path_in(root, "split");
    neatm_spec spec = gathering_spec();
    ck_assert_int_eq(run(&spec, whole, NULL, 0, message), NEATM_STATUS_OK);
    stopper s = {0, 1, 1}; /* neatm run 1, after generation 1 */
    ck_assert_int_eq(run(&spec, split, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    first_report f = {0, 0, 0};
    ck_assert_int_eq(resume_watching(&spec, split, &f), NEATM_STATUS_OK);
    ck_assert_int_eq(f.generation, 2);
    assert_same_run(whole, split, "neatm/run-00");
    assert_same_run(whole, split, "neatm/run-01");
    assert_same_run(whole, split, "neat/run-01");
    free(whole);
    free(split);
    remove_tree(root);
    free(root);
}
END_TEST

/* Bodies with a later sensor type (the light sensor): the checkpoint holds them in genome
 * format 2, and the resumed run is the uninterrupted one. */
START_TEST(gathering_with_light_sensors_resumes_exactly)
{
    char *root = make_temp_dir(), message[1024];
    char *whole = path_in(root, "whole"), *split = path_in(root, "split");
    neatm_spec spec = gathering_spec();
    neatm_gathering_params *p = neatm_gathering_edit(&spec);
    int light = neatm_sensor_type_named("light");
    p->neatm.start_sensors[light] = 1;
    p->neatm.add_ir = 0.4;
    p->neatm.add_type[light] = 0.3;
    ck_assert_int_eq(run(&spec, whole, NULL, 0, message), NEATM_STATUS_OK);
    stopper s = {0, 1, 1}; /* neatm run 1, after generation 1 */
    ck_assert_int_eq(run(&spec, split, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(split, "neatm/run-01/checkpoint");
    char *text = read_text(checkpoint);
    ck_assert_ptr_nonnull(strstr(text, "neatm-genome 2\n"));
    ck_assert_ptr_nonnull(strstr(text, "\ntype name=light fov="));
    free(text);
    free(checkpoint);
    first_report f = {0, 0, 0};
    ck_assert_int_eq(resume_watching(&spec, split, &f), NEATM_STATUS_OK);
    assert_same_run(whole, split, "neatm/run-00");
    assert_same_run(whole, split, "neatm/run-01");
    assert_same_run(whole, split, "neat/run-01");
    free(whole);
    free(split);
    remove_tree(root);
    free(root);
}
END_TEST

/* Make a stopped run, hand its checkpoint to damage(), and return the resume's message. */
static int resume_after(void (*damage)(const char *path), char *message)
{
    char *root = make_temp_dir();
    neatm_spec spec = xor_spec();
    stopper s = {0, 0, 4};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(root, "neat/run-00/checkpoint");
    damage(checkpoint);
    int rc = run(&spec, root, NULL, 1, message);
    free(checkpoint);
    remove_tree(root);
    free(root);
    return rc;
}

static void flip_a_byte(const char *path)
{
    char *text = read_text(path);
    text[strlen(text) / 2] ^= 0x04;
    write_text(path, text);
    free(text);
}

static void truncate_it(const char *path)
{
    char *text = read_text(path);
    text[strlen(text) * 2 / 3] = '\0';
    write_text(path, text);
    free(text);
}

static void other_version(const char *path)
{
    char *text = read_text(path);
    text[strlen("neatm-checkpoint ")] = '7';
    write_text(path, text);
    free(text);
}

static void empty_it(const char *path)
{
    write_text(path, "");
}

/* Make the checksums right again after an edit, as the writers make them: each genome's
 * over its lines up to "end", then the file's over everything before its last line. The
 * digits are rewritten in place (they keep their width). */
static void reseal(char *text)
{
    for (char *g = strstr(text, "neatm-genome 1\n"); g; g = strstr(g + 1, "neatm-genome 1\n")) {
        char *sum = strstr(g, "\nend\nchecksum ") + strlen("\nend\n");
        char hex[17];
        snprintf(hex, sizeof hex, "%016llx",
                 (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, g, (size_t)(sum - g)));
        memcpy(sum + strlen("checksum "), hex, 16);
    }
    char *last = text + strlen(text) - 1; /* the final newline */
    while (last > text && last[-1] != '\n')
        last--;
    char hex[17];
    snprintf(hex, sizeof hex, "%016llx",
             (unsigned long long)neatm_fnv1a(NEATM_FNV_OFFSET, text, (size_t)(last - text)));
    memcpy(last + strlen("checksum "), hex, 16);
}

/* text with the line that starts with prefix (the first after `after`) replaced by line. */
static char *with_line(const char *text, const char *after, const char *prefix, const char *line)
{
    char key[128];
    snprintf(key, sizeof key, "\n%s", prefix);
    const char *at = strstr(strstr(text, after), key) + 1, *end = strchr(at, '\n');
    char *out = malloc(strlen(text) + strlen(line) + 2);
    sprintf(out, "%.*s%s%s", (int)(at - text), text, line, end);
    return out;
}

/* What edit_and_reseal does to a checkpoint: up to three lines replaced. */
static const char *edits[3][3];

static void edit_and_reseal(const char *path)
{
    char *text = read_text(path);
    for (int k = 0; k < 3 && edits[k][0]; k++) {
        char *edited = with_line(text, edits[k][0], edits[k][1], edits[k][2]);
        free(text);
        text = edited;
    }
    reseal(text);
    write_text(path, text);
    free(text);
}

/* A stopped run whose checkpoint has one line replaced, checksums right, then resumed. */
static int resume_with_line(const char *after, const char *prefix, const char *line,
                            char *message)
{
    memset(edits, 0, sizeof edits);
    edits[0][0] = after;
    edits[0][1] = prefix;
    edits[0][2] = line;
    return resume_after(edit_and_reseal, message);
}

/* A checkpoint as neatm before species.csv wrote it: version 2, no species rows. */
static void as_version_2(const char *path)
{
    char *text = read_text(path);
    char *rows = strstr(text, "\nspecies-rows ") + 1, *champion = strstr(rows, "\nrun-champion ");
    memmove(rows, champion + 1, strlen(champion + 1) + 1);
    text[strlen("neatm-checkpoint ")] = '2';
    reseal(text);
    write_text(path, text);
    free(text);
}

START_TEST(a_version_2_checkpoint_resumes_without_species_csv)
{
    /* The run goes on; its species before the checkpoint are unknown, so it writes no
     * species.csv rather than one without them. */
    char *root = make_temp_dir(), message[1024];
    neatm_spec spec = xor_spec();
    stopper s = {0, 0, 4};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(root, "neat/run-00/checkpoint");
    as_version_2(checkpoint);
    ck_assert_int_eq(run(&spec, root, NULL, 1, message), NEATM_STATUS_OK);
    char *csv = path_in(root, "neat/run-00/generations.csv");
    char *species = path_in(root, "neat/run-00/species.csv");
    char *other = path_in(root, "neat/run-01/species.csv");
    ck_assert_int_eq(access(csv, F_OK), 0);
    ck_assert_int_ne(access(species, F_OK), 0);
    ck_assert_int_eq(access(other, F_OK), 0); /* a run started afresh has its species */
    free(checkpoint);
    free(csv);
    free(species);
    free(other);
    remove_tree(root);
    free(root);
}
END_TEST

/* The first population genome with one input node more: 3 inputs where XOR has 2. */
static void add_an_input(const char *path)
{
    char *text = read_text(path);
    char *nodes = strstr(strstr(text, "\ngenome 0 "), "\nnodes ") + 1;
    char *conns = strstr(nodes, "\nconns ") + 1;
    int n = atoi(nodes + strlen("nodes "));
    char *out = malloc(strlen(text) + 64);
    sprintf(out, "%.*snodes %d%.*s999999 input\n%s", (int)(nodes - text), text, n + 1,
            (int)(conns - strchr(nodes, '\n')), strchr(nodes, '\n'), conns);
    reseal(out);
    write_text(path, out);
    free(out);
    free(text);
}

START_TEST(a_checkpoint_genome_that_does_not_fit_the_task_is_refused)
{
    char message[1024];
    ck_assert_int_eq(resume_after(add_an_input, message), NEATM_STATUS_INVALID);
    ck_assert_msg(strstr(message, "3 inputs where the task has 2") != NULL, "%s", message);
}
END_TEST

START_TEST(counters_that_would_overflow_are_refused)
{
    char message[1024];
    ck_assert_int_eq(resume_with_line("run ", "evaluations ", "evaluations 9223372036854775807",
                                      message),
                     NEATM_STATUS_INVALID);
    ck_assert_msg(strstr(message, "evaluations") != NULL, "%s", message);
    ck_assert_int_eq(resume_with_line("population 2", "innovations ",
                                      "innovations 9223372036854775807 9 9", message),
                     NEATM_STATUS_INVALID);
    ck_assert_msg(strstr(message, "innovation") != NULL, "%s", message);
    ck_assert_int_eq(resume_with_line("population 2", "species-record ",
                                      "species-record 0 0x1p+1000 -2147483648", message),
                     NEATM_STATUS_INVALID);
    ck_assert_msg(strstr(message, "species") != NULL, "%s", message);
    ck_assert_int_eq(resume_with_line("run ", "record ",
                                      "record 1 1 2147483647 0 0x1p+0 0 0x0p+0 0x0p+0", message),
                     NEATM_STATUS_INVALID);
    ck_assert_msg(strstr(message, "record") != NULL, "%s", message);
}
END_TEST

/* Node and species ids at the top of their range: a run goes on without overflowing them
 * (under UBSan an overflow stops the test), and the run's files read back valid. */
START_TEST(ids_at_the_end_of_their_range_do_not_overflow)
{
    char *root = make_temp_dir(), message[1024];
    neatm_spec spec = xor_spec();
    spec.neat.add_node = 0.5; /* plenty of new nodes after the resume */
    stopper s = {0, 0, 4};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(root, "neat/run-00/checkpoint");
    char *text = read_text(checkpoint), innov[64], species[64];
    long long next_innov;
    int next_node, next_sensor, n_species, next_species;
    ck_assert_int_eq(sscanf(strstr(text, "\ninnovations "), " innovations %lld %d %d",
                            &next_innov, &next_node, &next_sensor), 3);
    ck_assert_int_eq(sscanf(strstr(text, "\nspecies "), " species %d %d", &n_species,
                            &next_species), 2);
    free(text);
    snprintf(innov, sizeof innov, "innovations %lld 2147483646 %d", next_innov, next_sensor);
    snprintf(species, sizeof species, "species %d 2147483647", n_species);
    memset(edits, 0, sizeof edits);
    edits[0][0] = edits[1][0] = "population 2";
    edits[0][1] = "innovations ";
    edits[0][2] = innov;
    edits[1][1] = "species ";
    edits[1][2] = species;
    edit_and_reseal(checkpoint);
    ck_assert_int_eq(run(&spec, root, NULL, 1, message), NEATM_STATUS_OK);
    char *champion = path_in(root, "neat/run-00/champion.genome");
    neatm_status err = {0};
    neatm_genome *g = neatm_genome_load(champion, &err);
    ck_assert_msg(g != NULL, "%s", status_text(&err));
    neatm_genome_destroy(g);
    free(champion);
    free(checkpoint);
    remove_tree(root);
    free(root);
}
END_TEST

START_TEST(broken_checkpoints_are_refused_with_a_reason)
{
    char message[1024];
    ck_assert_int_eq(resume_after(flip_a_byte, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "checksum"));
    ck_assert_int_eq(resume_after(truncate_it, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "truncated"));
    ck_assert_int_eq(resume_after(other_version, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "not a neatm checkpoint of this version"));
    ck_assert_int_eq(resume_after(empty_it, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "empty (not a neatm checkpoint)"));
}
END_TEST

START_TEST(a_changed_spec_is_refused_naming_the_change)
{
    char *root = make_temp_dir(), message[1024];
    neatm_spec spec = xor_spec();
    stopper s = {0, 0, 2};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    neatm_spec changed = spec;
    changed.neat.c1 = 2.0;
    ck_assert_int_eq(run(&changed, root, NULL, 1, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "neat.c1: 1 -> 2"));
    /* More generations, more runs, other threads: allowed. */
    neatm_spec longer = spec;
    longer.generations = 14;
    longer.runs = 3;
    longer.threads = 1;
    ck_assert_int_eq(run(&longer, root, NULL, 1, message), NEATM_STATUS_OK);
    char *csv = path_in(root, "neat/run-02/generations.csv");
    char *text = read_text(csv);
    ck_assert_ptr_nonnull(text);
    free(text);
    free(csv);
    remove_tree(root);
    free(root);
}
END_TEST


static int exists(const char *dir, const char *leaf)
{
    char *path = path_in(dir, leaf);
    int yes = access(path, F_OK) == 0;
    free(path);
    return yes;
}

/* The summary's warnings, written to a string. */
static char *summarize_warnings(const neatm_spec *spec, const char *dir)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    ck_assert_int_eq(neatm_experiment_summarize(spec, dir, 1, out, NULL), 0);
    fclose(out);
    return text;
}

START_TEST(another_experiments_runs_are_refused)
{
    char *root = make_temp_dir(), message[1024];
    neatm_spec a = xor_spec();
    ck_assert_int_eq(run(&a, root, NULL, 0, message), NEATM_STATUS_OK);
    /* B, another population, into the same folder: a fresh start is refused (A's results
     * are there), and a resume too: A's spec is not B's. */
    neatm_spec b = a;
    b.neat.population = 50;
    ck_assert_int_eq(run(&b, root, NULL, 0, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "already holds results"));
    ck_assert_int_eq(run(&b, root, NULL, 1, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "the spec changed since the run started"));
    /* The summary leaves them out, saying why. */
    char *warnings = summarize_warnings(&b, root);
    ck_assert_ptr_nonnull(strstr(warnings, "run-01/run.txt: made by another spec"));
    char *summary_path = path_in(root, "summary.json"), *summary = read_text(summary_path);
    ck_assert_ptr_nonnull(strstr(summary, "\"runs\": 0"));
    free(summary);
    free(summary_path);
    free(warnings);
    remove_tree(root);
    free(root);

    /* Without spec.resolved.yaml a changed spec is still refused, by the fingerprints. */
    root = make_temp_dir();
    stopper again = {0, 0, 2};
    ck_assert_int_eq(run(&a, root, &again, 0, message), NEATM_STATUS_INTERRUPTED);
    char *resolved = path_in(root, "spec.resolved.yaml");
    ck_assert_int_eq(remove(resolved), 0);
    neatm_spec changed = a;
    changed.neat.c1 = 2.0;
    ck_assert_int_eq(run(&changed, root, NULL, 1, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-00/checkpoint: made by another spec"));
    /* while what may change still may. */
    neatm_spec longer = a;
    longer.generations = 13;
    longer.threads = 1;
    ck_assert_int_eq(run(&longer, root, NULL, 1, message), NEATM_STATUS_OK);
    free(resolved);
    remove_tree(root);
    free(root);
}
END_TEST

static void change_a_hex_digit(const char *path)
{
    char *text = read_text(path), *digit = strstr(text, "best_fitness 0x1.");
    ck_assert_ptr_nonnull(digit);
    digit += strlen("best_fitness 0x1.");
    *digit = *digit == '9' ? 'a' : *digit == 'f' ? 'e' : (char)(*digit + 1);
    write_text(path, text);
    free(text);
}

/* A finished run, then leaf of its first run damaged: the resume's verdict. */
static int resume_finished_after(void (*damage)(const char *path), const char *leaf,
                                 char *message, char **warnings)
{
    char *root = make_temp_dir();
    neatm_spec spec = xor_spec();
    ck_assert_int_eq(run(&spec, root, NULL, 0, message), NEATM_STATUS_OK);
    char *path = path_in(root, leaf);
    damage(path);
    int rc = run(&spec, root, NULL, 1, message);
    *warnings = summarize_warnings(&spec, root);
    free(path);
    remove_tree(root);
    free(root);
    return rc;
}

START_TEST(corrupted_finished_runs_are_refused)
{
    char message[1024], *warnings;
    ck_assert_int_eq(resume_finished_after(change_a_hex_digit, "neat/run-00/run.txt", message,
                                           &warnings),
                     NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-00/run.txt: corrupted (checksum mismatch)"));
    ck_assert_ptr_nonnull(strstr(warnings, "run-00/run.txt: corrupted (checksum mismatch)"));
    free(warnings);
    ck_assert_int_eq(resume_finished_after(flip_a_byte, "neat/run-00/champion.genome", message,
                                           &warnings),
                     NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-00/champion.genome: corrupted"));
    ck_assert_ptr_nonnull(strstr(warnings, "run-00/champion.genome: corrupted"));
    free(warnings);
    ck_assert_int_eq(resume_finished_after(flip_a_byte, "neat/run-01/generations.csv", message,
                                           &warnings),
                     NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-01/generations.csv: corrupted"));
    ck_assert_ptr_nonnull(strstr(warnings, "run-01/generations.csv: corrupted"));
    free(warnings);
}
END_TEST

START_TEST(a_finished_runs_leftover_checkpoint_is_removed)
{
    char *root = make_temp_dir(), message[1024];
    neatm_spec spec = xor_spec();
    spec.runs = 1;
    stopper s = {0, 0, 4};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(root, "neat/run-00/checkpoint");
    char *saved = read_text(checkpoint);
    ck_assert_int_eq(run(&spec, root, NULL, 1, message), NEATM_STATUS_OK);
    char *record = path_in(root, "neat/run-00/run.txt"), *finished = read_text(record);
    /* As a kill between run.txt's rename and the checkpoint's removal leaves it. */
    write_text(checkpoint, saved);
    ck_assert_int_eq(run(&spec, root, NULL, 1, message), NEATM_STATUS_OK);
    ck_assert_msg(access(checkpoint, F_OK) != 0, "the leftover checkpoint stays");
    char *after = read_text(record);
    ck_assert_str_eq(after, finished);
    free(after);
    free(finished);
    free(record);
    free(saved);
    free(checkpoint);
    remove_tree(root);
    free(root);
}
END_TEST

/* Every path under dir with its size, time of change and checksum, as text. */
static char *folder_state(const char *dir)
{
    char command[1024];
    snprintf(command, sizeof command, "find '%s' -exec stat -c '%%n %%s %%y' {} + | sort; "
             "find '%s' -type f -exec cksum {} + | sort", dir, dir);
    FILE *p = popen(command, "r");
    ck_assert_ptr_nonnull(p);
    char *text = NULL;
    size_t len = 0;
    char chunk[4096];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, p)) > 0) {
        text = realloc(text, len + n + 1);
        memcpy(text + len, chunk, n);
        len += n;
    }
    ck_assert_int_eq(pclose(p), 0);
    ck_assert_msg(len > 0, "nothing listed in %s", dir);
    text[len] = '\0';
    return text;
}

/* An MPI rank but 0 runs the experiment alongside rank 0 as a mirror: it goes on from the
 * same checkpoints and skips the same finished runs, and writes, removes and locks nothing. */
START_TEST(a_mirror_resumes_as_the_writer_does_and_writes_nothing)
{
    char *root = make_temp_dir(), message[1024];
    neatm_spec spec = xor_spec();
    stopper in_first = {0, 0, 4}, in_second = {0, 1, 3};
    ck_assert_int_eq(run(&spec, root, &in_first, 0, message), NEATM_STATUS_INTERRUPTED);
    char *checkpoint = path_in(root, "neat/run-00/checkpoint");
    char *saved = read_text(checkpoint);
    ck_assert_int_eq(run(&spec, root, &in_second, 1, message), NEATM_STATUS_INTERRUPTED);
    write_text(checkpoint, saved); /* a finished run's leftover: a writer would remove it */
    char *before = folder_state(root);

    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = root;
    opt.resume = 1;
    opt.mirror = 1;
    first_report mirrored = {0, 0, 0}, written = {0, 0, 0};
    opt.progress = note_first;
    opt.progress_ctx = &mirrored;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *after = folder_state(root);
    ck_assert_str_eq(after, before);
    ck_assert_int_eq(resume_watching(&spec, root, &written), NEATM_STATUS_OK);
    ck_assert_int_eq(mirrored.job, 1);
    ck_assert_int_eq(mirrored.generation, written.generation);
    ck_assert_int_eq(written.generation, 4);

    /* A fresh run: not even the folder. */
    char *fresh = path_in(root, "fresh");
    opt.out_dir = fresh;
    opt.resume = 0;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    ck_assert_msg(access(fresh, F_OK) != 0, "a mirror made %s", fresh);
    free(fresh);
    free(after);
    free(before);
    free(saved);
    free(checkpoint);
    remove_tree(root);
    free(root);
}
END_TEST

static void make_fifo(const char *path)
{
    remove(path);
    ck_assert_int_eq(mkfifo(path, 0600), 0);
}

START_TEST(fifos_are_refused_not_waited_on)
{
    alarm(60); /* watchdog: a reader blocked on a FIFO never returns */
    char message[1024], *warnings;
    ck_assert_int_eq(resume_finished_after(make_fifo, "neat/run-00/run.txt", message, &warnings),
                     NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-00/run.txt: not a regular file"));
    free(warnings);
    ck_assert_int_eq(resume_after(make_fifo, message), NEATM_STATUS_INVALID);
    ck_assert_ptr_nonnull(strstr(message, "run-00/checkpoint: not a regular file"));
    char *root = make_temp_dir(), *fifo = path_in(root, "g.genome");
    neatm_status err = {0};
    make_fifo(fifo);
    ck_assert_ptr_null(neatm_genome_load(fifo, &err));
    ck_assert_str_eq(err.message, "not a regular file");
    ck_assert_str_eq(err.file, fifo); /* the status names the file apart */
    uint64_t seed;
    int generation;
    char *record = path_in(root, "run.txt");
    make_fifo(record);
    ck_assert_int_eq(neatm_run_origin(record, &seed, &generation, &err), -1);
    ck_assert_ptr_nonnull(strstr(status_text(&err), "not a regular file"));
    free(record);
    free(fifo);
    remove_tree(root);
    free(root);
    alarm(0);
}
END_TEST

static void touch(const char *dir, const char *leaf)
{
    char *path = path_in(dir, leaf);
    write_text(path, "x");
    free(path);
}

START_TEST(a_resume_removes_only_dead_temporaries_of_this_host)
{
    char *root = make_temp_dir(), message[1024], host[64] = "";
    neatm_spec spec = xor_spec();
    stopper s = {0, 0, 2};
    ck_assert_int_eq(run(&spec, root, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    ck_assert_int_eq(gethostname(host, sizeof host - 1), 0);
    pid_t child = fork(); /* a PID surely dead: that of a child that exited and was reaped */
    if (child == 0)
        _exit(0);
    ck_assert_int_eq(waitpid(child, NULL, 0), child);
    char dead[200], live[200], elsewhere[200];
    snprintf(dead, sizeof dead, "neat/run-00/.checkpoint.neatm-tmp.%s.%ld.3", host, (long)child);
    snprintf(live, sizeof live, "neat/run-00/.checkpoint.neatm-tmp.%s.%ld.3", host,
             (long)getppid());
    snprintf(elsewhere, sizeof elsewhere, "neat/run-00/.checkpoint.neatm-tmp.%s-other.%ld.3",
             host, (long)child);
    const char *users[] = {"notes.tmp.txt", "neat/run-00/notes.tmp.txt",
                           "neat/run-00/checkpoint.tmp.12"};
    touch(root, dead);
    touch(root, live);
    touch(root, elsewhere);
    for (int i = 0; i < 3; i++)
        touch(root, users[i]);
    ck_assert_int_eq(run(&spec, root, NULL, 1, message), NEATM_STATUS_OK);
    ck_assert_msg(!exists(root, dead), "a dead process's temporary stays");
    ck_assert_msg(exists(root, live), "a live process's temporary is removed");
    ck_assert_msg(exists(root, elsewhere), "another host's temporary is removed");
    for (int i = 0; i < 3; i++)
        ck_assert_msg(exists(root, users[i]), "%s is removed", users[i]);
    remove_tree(root);
    free(root);
}
END_TEST

/* The checkpoint interval: a run killed (kill -9) or stopped (Ctrl-C) after generation 8 of
 * 12 resumes from its last checkpoint and ends exactly as one never stopped. */
static neatm_spec interval_spec(int every_generations, double every_seconds)
{
    neatm_spec spec = xor_spec();
    spec.runs = 1;
    spec.threads = 1; /* serial: the forked child below runs no OpenMP */
    spec.checkpoint_generations = every_generations;
    spec.checkpoint_seconds = every_seconds;
    return spec;
}

static void kill_self_at(void *ctx, const neatm_progress *p)
{
    if (p->generation == *(const int *)ctx)
        raise(SIGKILL); /* as kill -9 would: nothing after this generation's progress */
}

/* Run spec into dir in a child that kills itself after generation `at` is reported. */
static void run_killed_at(const neatm_spec *spec, const char *dir, int at)
{
    pid_t child = fork();
    ck_assert_int_ge(child, 0);
    if (child == 0) {
        neatm_run_options opt;
        memset(&opt, 0, sizeof opt);
        opt.out_dir = dir;
        opt.progress = kill_self_at;
        opt.progress_ctx = &at;
        neatm_experiment_run(spec, &opt);
        _exit(0);
    }
    int wstatus;
    ck_assert_int_eq(waitpid(child, &wstatus, 0), child);
    ck_assert_msg(WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGKILL, "the child was not killed");
}

/* Killed (or, with stop, stopped) after generation index 7, resumed: it starts at
 * resume_from and ends as the uninterrupted run in whole. */
static void interrupted_resumes_from(const neatm_spec *spec, int stop, int resume_from)
{
    char *root = make_temp_dir(), message[1024];
    char *whole = path_in(root, "whole"), *cut = path_in(root, "cut");
    if (stop) {
        stopper s = {0, 0, 7};
        ck_assert_int_eq(run(spec, cut, &s, 0, message), NEATM_STATUS_INTERRUPTED);
    } else {
        run_killed_at(spec, cut, 7);
    }
    first_report f = {0, 0, 0};
    ck_assert_int_eq(resume_watching(spec, cut, &f), NEATM_STATUS_OK);
    ck_assert_int_eq(f.generation, resume_from);
    ck_assert_int_eq(run(spec, whole, NULL, 0, message), NEATM_STATUS_OK);
    assert_same_run(whole, cut, "neat/run-00");
    remove_tree(root);
    free(root);
    free(whole);
    free(cut);
}

START_TEST(a_checkpoint_every_generation_by_default)
{
    neatm_spec spec = interval_spec(1, 0.0);
    ck_assert_int_eq(neatm_default_spec().checkpoint_generations, 1);
    interrupted_resumes_from(&spec, 0, 8);
}
END_TEST

START_TEST(killed_between_checkpoints_recomputes_only_the_lost_generations)
{
    neatm_spec every5 = interval_spec(5, 0.0), never = interval_spec(0, 0.0);
    interrupted_resumes_from(&every5, 0, 5); /* the checkpoint after generation 5 */
    interrupted_resumes_from(&never, 0, 0);  /* none: from the start */
}
END_TEST

START_TEST(a_stop_leaves_the_checkpoint_of_the_last_generation)
{
    neatm_spec every5 = interval_spec(5, 0.0), never = interval_spec(0, 0.0);
    interrupted_resumes_from(&every5, 1, 8);
    interrupted_resumes_from(&never, 1, 8);
}
END_TEST

START_TEST(a_checkpoint_by_time)
{
    /* Due whenever a generation took longer than a nanosecond: after each; never within
     * 10^9 s. */
    neatm_spec often = interval_spec(0, 1e-9), rarely = interval_spec(0, 1e9);
    interrupted_resumes_from(&often, 0, 8);
    interrupted_resumes_from(&rarely, 0, 0);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("resume");
    TCase *tc = tcase_create("resume");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, a_resumed_run_equals_an_uninterrupted_one);
    tcase_add_test(tc, stop_at_fitness_stops_at_the_first_generation_that_reaches_it_and_resumes);
    tcase_add_test(tc, gathering_with_bodies_resumes_exactly);
    tcase_add_test(tc, gathering_with_light_sensors_resumes_exactly);
    tcase_add_test(tc, a_version_2_checkpoint_resumes_without_species_csv);
    tcase_add_test(tc, broken_checkpoints_are_refused_with_a_reason);
    tcase_add_test(tc, a_changed_spec_is_refused_naming_the_change);
    tcase_add_test(tc, a_checkpoint_genome_that_does_not_fit_the_task_is_refused);
    tcase_add_test(tc, counters_that_would_overflow_are_refused);
    tcase_add_test(tc, ids_at_the_end_of_their_range_do_not_overflow);
    tcase_add_test(tc, another_experiments_runs_are_refused);
    tcase_add_test(tc, corrupted_finished_runs_are_refused);
    tcase_add_test(tc, a_finished_runs_leftover_checkpoint_is_removed);
    tcase_add_test(tc, a_mirror_resumes_as_the_writer_does_and_writes_nothing);
    tcase_add_test(tc, fifos_are_refused_not_waited_on);
    tcase_add_test(tc, a_resume_removes_only_dead_temporaries_of_this_host);
    tcase_add_test(tc, a_checkpoint_every_generation_by_default);
    tcase_add_test(tc, killed_between_checkpoints_recomputes_only_the_lost_generations);
    tcase_add_test(tc, a_stop_leaves_the_checkpoint_of_the_last_generation);
    tcase_add_test(tc, a_checkpoint_by_time);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
