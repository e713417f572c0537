/* End to end through the library: a run writes its files, and the thread count changes no
 * result. */
#include "genome_internal.h"
#include "helpers.h"
#include "task_gathering.h"
#include "util.h"

#include <errno.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *path_in(const char *dir, const char *leaf)
{
    char *p = malloc(strlen(dir) + strlen(leaf) + 2);
    sprintf(p, "%s/%s", dir, leaf);
    return p;
}

/* A run of XOR worked out again from its population, as the runner should report it. */
typedef struct replayed {
    long long evaluations;   /* up to and including the first solved genome, or all */
    int solve_generation;    /* -1: none */
    double best;             /* the best fitness of any generation */
    double mean[8];          /* the first generations' mean fitness */
} replayed;

static replayed replay_xor_run(const neatm_spec *spec, uint64_t seed)
{
    neatm_neat_def def = neatm_experiment_def(spec, NEATM_METHOD_NEAT);
    neatm_population *pop = neatm_population_create(&def, seed);
    replayed r = {0, -1, -INFINITY, {0}};
    for (int gen = 0; gen < spec->generations && r.solve_generation < 0; gen++) {
        neatm_population_evaluate(pop, task_xor()->evaluate, NULL);
        double sum = 0.0;
        for (int i = 0; i < def.population; i++) {
            const neatm_genome *g = neatm_population_genome(pop, i);
            sum += g->fitness;
            r.best = g->fitness > r.best ? g->fitness : r.best;
            if (g->solved && r.solve_generation < 0) {
                r.solve_generation = gen;
                r.evaluations += i + 1;
            }
        }
        if (gen < 8)
            r.mean[gen] = sum / def.population;
        if (r.solve_generation < 0)
            r.evaluations += def.population;
        neatm_population_reproduce(pop);
    }
    neatm_population_destroy(pop);
    return r;
}

/* The first record's seed in a summary. */
static uint64_t first_record_seed(const char *summary)
{
    unsigned long long seed = 0;
    const char *rec = strstr(summary, "\"records\"");
    ck_assert_ptr_nonnull(rec);
    ck_assert_int_eq(sscanf(strstr(rec, "\"seed\": "), "\"seed\": %llu", &seed), 1);
    return seed;
}

static char *run_xor(int threads, const char *dir)
{
    neatm_spec spec = neatm_default_spec();
    spec.runs = 2;
    spec.generations = 25;
    spec.seed = 99;
    spec.threads = threads;
    spec.stop_when_solved = 0;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    char *out = path_in(dir, threads == 1 ? "t1" : "t2");
    opt.out_dir = out;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    return out;
}

START_TEST(same_seed_same_results_for_any_thread_count)
{
    char *dir = make_temp_dir();
    char *one = run_xor(1, dir), *two = run_xor(2, dir);
    const char *files[] = {"neat/run-00/champion.genome", "neat/run-01/champion.genome",
                           "neat/run-00/generations.csv", "neat/run-01/generations.csv"};
    for (int i = 0; i < 4; i++) {
        char *a = path_in(one, files[i]), *b = path_in(two, files[i]);
        char *ta = read_text(a), *tb = read_text(b);
        ck_assert_msg(ta && tb, "missing %s", files[i]);
        if (strstr(files[i], ".csv")) {
            char *ca = without_timing_columns(ta), *cb = without_timing_columns(tb);
            ck_assert_str_eq(ca, cb);
            ck_assert_int_gt((int)strlen(ca), 200);
            free(ca);
            free(cb);
        } else {
            ck_assert_str_eq(ta, tb);
        }
        free(a);
        free(b);
        free(ta);
        free(tb);
    }
    /* Different runs are different: the seed reaches them. */
    char *g0 = path_in(one, files[0]), *g1 = path_in(one, files[1]);
    char *t0 = read_text(g0), *t1 = read_text(g1);
    ck_assert_str_ne(t0, t1);
    free(g0);
    free(g1);
    free(t0);
    free(t1);
    free(one);
    free(two);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(summary_counts_evaluations_up_to_the_first_solution)
{
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 3;
    spec.generations = 300;
    spec.threads = 1;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *summary_path = path_in(dir, "summary.json");
    char *summary = read_text(summary_path);
    ck_assert_ptr_nonnull(strstr(summary, "\"solved_runs\": 3"));
    /* Each record's evaluations lie inside its solving generation, the last it ran. */
    const char *rec = summary;
    long long first_evals = -1;
    int checked = 0;
    while ((rec = strstr(rec, "\"generations\": ")) != NULL) {
        long long evals;
        int gens, gen;
        ck_assert_int_eq(sscanf(rec, "\"generations\": %d, \"solved\": true, \"evaluations\": "
                                     "%lld, \"solve_generation\": %d", &gens, &evals, &gen), 3);
        ck_assert_int_gt(evals, (long long)gen * 150);
        ck_assert_int_le(evals, (long long)(gen + 1) * 150);
        ck_assert_int_eq(gens, gen + 1);
        first_evals = first_evals < 0 ? evals : first_evals;
        rec++;
        checked++;
    }
    ck_assert_int_eq(checked, 3);
    /* Run 0's count, worked out again: up to and including its first solved genome. */
    replayed r = replay_xor_run(&spec, first_record_seed(summary));
    ck_assert_int_ge(r.solve_generation, 0);
    ck_assert_int_eq(first_evals, r.evaluations);
    /* The run stopped at its solution: generations.csv's last row says solved. */
    char *csv_path = path_in(dir, "neat/run-00/generations.csv");
    char *csv = read_text(csv_path);
    char *last = csv + strlen(csv) - 2;
    while (last > csv && *last != '\n')
        last--;
    int field = 0;
    char *p = last + 1;
    while (field < 18)
        field += *p++ == ',';
    ck_assert_int_gt(atoi(p), 0);
    free(csv);
    free(csv_path);
    free(summary);
    free(summary_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* Column `field` (0 = the first) of a CSV line. */
static double csv_field(const char *line, int field)
{
    for (int f = 0; f < field; f++)
        line = strchr(line, ',') + 1;
    return strtod(line, NULL);
}

START_TEST(a_run_reports_what_its_population_did)
{
    /* Four generations of XOR solve nothing: the champion is the best genome of them all,
     * and each row's mean fitness is its generation's mean. */
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 1;
    spec.generations = 4;
    spec.seed = 7;
    spec.threads = 1;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *summary_path = path_in(dir, "summary.json");
    char *summary = read_text(summary_path);
    replayed r = replay_xor_run(&spec, first_record_seed(summary));
    ck_assert_int_eq(r.solve_generation, -1);
    char *genome_path = path_in(dir, "neat/run-00/champion.genome");
    neatm_status err = {0};
    neatm_genome *champion = neatm_genome_load(genome_path, &err);
    ck_assert_msg(champion != NULL, "%s", status_text(&err));
    ck_assert_double_eq(champion->fitness, r.best);
    char *csv_path = path_in(dir, "neat/run-00/generations.csv");
    char *csv = read_text(csv_path);
    const char *line = strchr(csv, '\n') + 1; /* past the header */
    for (int gen = 0; gen < 4; gen++) {
        ck_assert_int_eq((int)csv_field(line, 0), gen);
        ck_assert_double_eq_tol(csv_field(line, 2), r.mean[gen], 1e-12);
        line = strchr(line, '\n') + 1;
    }
    neatm_genome_destroy(champion);
    free(csv);
    free(csv_path);
    free(genome_path);
    free(summary);
    free(summary_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* What progress reports of each generation's species and spread, kept for after the run. */
typedef struct species_seen {
    char text[8192];             /* as species.csv's rows */
    size_t len;
    double min[4], median[4], max[4];
} species_seen;

static void keep_species(void *ctx, const neatm_progress *p)
{
    species_seen *seen = ctx;
    for (int s = 0; s < p->n_species_stats; s++) {
        const neatm_species_stats *st = &p->species_stats[s];
        seen->len += (size_t)snprintf(seen->text + seen->len, sizeof seen->text - seen->len,
                                      "%d,%d,%d,%d,%.17g,%.17g,%.17g\n", p->generation,
                                      st->role, st->id, st->size, st->min_fitness,
                                      st->mean_fitness, st->max_fitness);
    }
    seen->min[p->generation] = p->min_fitness;
    seen->median[p->generation] = p->median_fitness;
    seen->max[p->generation] = p->max_fitness;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

START_TEST(a_run_records_each_generations_species)
{
    /* species.csv and the progress reports hold, per generation, each species' id, size and
     * its members' least, mean and greatest fitness, as the population worked out again
     * through the public API has them; the reports add the generation's spread. */
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 1;
    spec.generations = 4;
    spec.seed = 7;
    spec.threads = 1;
    species_seen seen = {{0}, 0, {0}, {0}, {0}};
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.progress = keep_species;
    opt.progress_ctx = &seen;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *summary_path = path_in(dir, "summary.json");
    char *summary = read_text(summary_path);
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEAT);
    neatm_population *pop = neatm_population_create(&def, first_record_seed(summary));
    char want[8192] = "generation,role,species,size,min_fitness,mean_fitness,max_fitness\n";
    size_t len = strlen(want);
    double *fit = malloc((size_t)def.population * sizeof *fit);
    for (int gen = 0; gen < spec.generations; gen++) {
        neatm_population_evaluate(pop, task_xor()->evaluate, NULL);
        int sizes = 0;
        for (int s = 0; s < neatm_population_species_count(pop); s++) {
            double lo = INFINITY, hi = -INFINITY, sum = 0.0;
            int n = 0;
            for (int i = 0; i < def.population; i++) {
                if (neatm_population_species_of(pop, i) != s)
                    continue;
                double f = neatm_population_genome(pop, i)->fitness;
                lo = fmin(lo, f);
                hi = fmax(hi, f);
                sum += f;
                n++;
            }
            ck_assert_int_eq(n, neatm_population_species_size(pop, s));
            sizes += n;
            len += (size_t)snprintf(want + len, sizeof want - len,
                                    "%d,0,%d,%d,%.17g,%.17g,%.17g\n", gen,
                                    neatm_population_species_id(pop, s), n, lo, sum / n, hi);
        }
        ck_assert_int_eq(sizes, def.population);
        for (int i = 0; i < def.population; i++)
            fit[i] = neatm_population_genome(pop, i)->fitness;
        qsort(fit, (size_t)def.population, sizeof *fit, compare_doubles);
        ck_assert_double_eq(seen.min[gen], fit[0]);
        ck_assert_double_eq(seen.max[gen], fit[def.population - 1]);
        ck_assert_double_eq(seen.median[gen], (fit[def.population / 2 - 1] +
                                               fit[def.population / 2]) / 2);
        neatm_population_reproduce(pop);
    }
    char *csv_path = path_in(dir, "neat/run-00/species.csv");
    char *csv = read_text(csv_path);
    ck_assert_msg(csv != NULL, "no species.csv");
    /* Long texts: Check cannot print them, so say which differs. */
    ck_assert_msg(strcmp(csv, want) == 0, "species.csv is not the population's:\n%.600s", csv);
    ck_assert_msg(strcmp(seen.text, strchr(want, '\n') + 1) == 0,
                  "progress species are not the population's:\n%.600s", seen.text);
    free(fit);
    free(csv);
    free(csv_path);
    neatm_population_destroy(pop);
    free(summary);
    free(summary_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

static volatile sig_atomic_t stop_now = 1;

START_TEST(a_stop_request_keeps_only_finished_runs)
{
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 3;
    spec.threads = 1;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.stop = &stop_now;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_INTERRUPTED);
    char *summary_path = path_in(dir, "summary.json");
    char *summary = read_text(summary_path);
    ck_assert_ptr_nonnull(summary);
    ck_assert_ptr_nonnull(strstr(summary, "\"runs\": 0"));
    char *run_dir = path_in(dir, "neat/run-00/generations.csv");
    ck_assert_ptr_null(read_text(run_dir));
    free(run_dir);
    free(summary);
    free(summary_path);
    remove_tree(dir);
    free(dir);
}
END_TEST


static void stop_at_once(void *ctx, const neatm_progress *p)
{
    (void)p;
    *(volatile sig_atomic_t *)ctx = 1;
}

START_TEST(a_stop_in_a_runs_last_generation_ends_the_experiment_after_that_run)
{
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 3;
    spec.generations = 1; /* every generation is a run's last */
    spec.threads = 1;
    volatile sig_atomic_t stop = 0;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.stop = &stop;
    opt.progress = stop_at_once;
    opt.progress_ctx = (void *)&stop;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_INTERRUPTED);
    char *finished = path_in(dir, "neat/run-00/run.txt"), *next = path_in(dir, "neat/run-01");
    ck_assert_msg(access(finished, F_OK) == 0, "the run in its last generation did not finish");
    ck_assert_msg(access(next, F_OK) != 0, "the next run started after the stop");
    free(finished);
    free(next);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* A finished run's run.txt names the commit that finished it, as summary.json's record does;
 * one written before the commit was recorded (an earlier neatm) still counts as finished. */
START_TEST(a_run_records_the_commit_that_finished_it)
{
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.runs = 1;
    spec.generations = 2;
    spec.threads = 1;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *record = path_in(dir, "neat/run-00/run.txt"), *summary = path_in(dir, "summary.json");
    size_t len;
    char *body = neatm_read_checksummed(record, "neatm-run 2", "run record", 1 << 20, &len,
                                        NULL);
    ck_assert_ptr_nonnull(body);
    char *line = strstr(body, "\ncommit ");
    ck_assert_ptr_nonnull(line);
    char commit[64] = "";
    ck_assert_int_eq(sscanf(line, "\ncommit %63s", commit), 1);
    char *text = read_text(summary), want[96];
    snprintf(want, sizeof want, "\"commit\": \"%s\"", commit);
    ck_assert_ptr_nonnull(strstr(strstr(text, "\"records\""), want));
    free(text);
    /* The same record without its commit line, as neatm wrote them before. */
    char *end = strchr(line + 1, '\n');
    memmove(line, end, strlen(end) + 1);
    ck_assert_ptr_null(strstr(body, "commit"));
    ck_assert_int_eq(neatm_write_checksummed(record, body, strlen(body)), 0);
    opt.resume = 1;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    text = read_text(summary);
    ck_assert_ptr_nonnull(strstr(text, "\"runs\": 1"));
    ck_assert_ptr_null(strstr(strstr(text, "\"records\""), "\"commit\""));
    free(text);
    free(body);
    free(record);
    free(summary);
    remove_tree(dir);
    free(dir);
}
END_TEST

/* A second experiment started into the same folder while the first runs (from the first's
 * progress callback: the same process, but its own lock file descriptions, as another
 * process would have). */
typedef struct intruder {
    neatm_spec spec;
    const char *dir;
    const char *only_method; /* NULL: the whole spec */
    int only_run;
    int tried, status;
    char message[1024];
} intruder;

static void intrude(void *ctx, const neatm_progress *p)
{
    (void)p;
    intruder *in = ctx;
    if (in->tried++)
        return;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = in->dir;
    opt.only_method = in->only_method;
    opt.only_run = in->only_run;
    neatm_status status = {0};
    opt.status = &status;
    opt.force = 1; /* over the results of the test's earlier calls, if it gets the folder */
    in->status = neatm_experiment_run(&in->spec, &opt);
    snprintf(in->message, sizeof in->message, "%s", status_text(&status));
}

/* Run (holder_only, 0), or the whole spec, into dir; start the intruder during it. */
static int run_with_intruder(const char *dir, const char *holder_only, intruder *in)
{
    neatm_spec spec = neatm_default_spec();
    spec.runs = 2;
    spec.generations = 3;
    spec.threads = 1;
    spec.stop_when_solved = 0;
    in->spec = spec;
    in->spec.seed = 77;
    in->dir = dir;
    in->tried = 0;
    in->message[0] = '\0';
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    opt.only_method = holder_only;
    opt.only_run = 0;
    opt.progress = intrude;
    opt.progress_ctx = in;
    opt.force = 1; /* the folder holds the last call's results */
    return neatm_experiment_run(&spec, &opt);
}

START_TEST(a_folder_in_use_is_refused)
{
    char *dir = make_temp_dir(), holder[64];
    snprintf(holder, sizeof holder, "pid %ld on ", (long)getpid());
    intruder in;
    memset(&in, 0, sizeof in);
    /* Two runs of the whole spec: the second is refused, naming the folder and its holder,
     * and writes nothing (spec.resolved.yaml stays the first's, seed 1). */
    ck_assert_int_eq(run_with_intruder(dir, NULL, &in), NEATM_STATUS_OK);
    ck_assert_int_eq(in.status, NEATM_STATUS_BUSY);
    ck_assert_ptr_nonnull(strstr(in.message, dir));
    ck_assert_ptr_nonnull(strstr(in.message, holder));
    char *resolved = path_in(dir, "spec.resolved.yaml"), *text = read_text(resolved);
    ck_assert_ptr_nonnull(strstr(text, "\nseed: 1\n"));
    free(text);
    /* --only against a whole-spec run: refused. */
    in.only_method = "neat";
    in.only_run = 1;
    ck_assert_int_eq(run_with_intruder(dir, NULL, &in), NEATM_STATUS_OK);
    ck_assert_int_eq(in.status, NEATM_STATUS_BUSY);
    /* --only beside --only: another run goes in parallel, the same run is refused. */
    in.spec.seed = 1;
    ck_assert_int_eq(run_with_intruder(dir, "neat", &in), NEATM_STATUS_OK);
    ck_assert_int_eq(in.status, NEATM_STATUS_OK);
    in.only_run = 0;
    ck_assert_int_eq(run_with_intruder(dir, "neat", &in), NEATM_STATUS_OK);
    ck_assert_int_eq(in.status, NEATM_STATUS_BUSY);
    ck_assert_ptr_nonnull(strstr(in.message, "neat/run-00"));
    ck_assert_ptr_nonnull(strstr(in.message, holder));
    /* A whole-spec run beside --only runs: refused. */
    in.only_method = NULL;
    ck_assert_int_eq(run_with_intruder(dir, "neat", &in), NEATM_STATUS_OK);
    ck_assert_int_eq(in.status, NEATM_STATUS_BUSY);
    ck_assert_ptr_nonnull(strstr(in.message, "--only"));
    /* Once the holder is gone the folder is free again. */
    ck_assert_int_eq(run_with_intruder(dir, NULL, &in), NEATM_STATUS_OK);
    in.tried = 0;
    intrude(&in, NULL);
    ck_assert_int_eq(in.status, NEATM_STATUS_OK);
    free(resolved);
    remove_tree(dir);
    free(dir);
}
END_TEST

static void stop_after_first_generation(void *ctx, const neatm_progress *progress)
{
    (void)progress;
    *(volatile sig_atomic_t *)ctx = 1;
}

START_TEST(a_huge_generation_cap_costs_only_the_generations_made)
{
    /* Rows used to be allocated for the cap up front: INT_MAX of them is 300 GB. Past the
     * schema here (which stops at 10^5), as a library user may; the run ends at its solution. */
    char *dir = make_temp_dir();
    neatm_spec spec = neatm_default_spec();
    spec.generations = INT_MAX;
    spec.threads = 1;
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    /* Stopped after its first generation and resumed: the checkpoint's rows grow too. Its
     * spec.resolved.yaml (past the schema) goes, so that the resume reads the checkpoint. */
    volatile sig_atomic_t stop = 0;
    opt.stop = &stop;
    opt.progress = stop_after_first_generation;
    opt.progress_ctx = (void *)&stop;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_INTERRUPTED);
    char *resolved = path_in(dir, "spec.resolved.yaml");
    remove(resolved);
    free(resolved);
    stop = 0;
    opt.progress = NULL;
    opt.resume = 1;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
    char *summary_path = path_in(dir, "summary.json");
    char *summary = read_text(summary_path);
    ck_assert_ptr_nonnull(strstr(summary, "\"solved_runs\": 1"));
    free(summary);
    free(summary_path);
    remove_tree(dir);
    free(dir);
}
END_TEST

START_TEST(mkdirs_makes_folders_and_refuses_what_is_none)
{
    char *dir = make_temp_dir();
    char *deep = path_in(dir, "a/b/c/");
    struct stat st;
    ck_assert_int_eq(neatm_mkdirs(deep), 0);
    ck_assert(stat(deep, &st) == 0 && S_ISDIR(st.st_mode));
    ck_assert_int_eq(neatm_mkdirs(deep), 0); /* already there */
    ck_assert_int_eq(neatm_mkdirs("/"), 0);
    /* "" once read past its end (an ASan heap-buffer-overflow). */
    ck_assert_int_eq(neatm_mkdirs(""), -1);
    ck_assert_int_eq(errno, ENOENT);
    /* A file of that name is no folder, though mkdir says EEXIST. */
    char *file = path_in(dir, "file");
    write_text(file, "x");
    ck_assert_int_eq(neatm_mkdirs(file), -1);
    ck_assert_int_eq(errno, ENOTDIR);
    free(file);
    free(deep);
    remove_tree(dir);
    free(dir);
}
END_TEST


/* The thread count is the population's own (its def's), not the process's: a run leaves
 * OpenMP's setting alone, and one, two or three threads evaluate alike. */
START_TEST(threads_are_the_populations_own)
{
#ifdef _OPENMP
    int before = omp_get_max_threads();
#endif
    neatm_spec spec = tiny_gathering_spec(8, 2, 100);
    spec.generations = 1;
    spec.threads = 3;
    char *dir = make_temp_dir();
    neatm_run_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out_dir = dir;
    ck_assert_int_eq(neatm_experiment_run(&spec, &opt), NEATM_STATUS_OK);
#ifdef _OPENMP
    ck_assert_int_eq(omp_get_max_threads(), before);
#endif
    neatm_neat_def def = neatm_experiment_def(&spec, NEATM_METHOD_NEATM);
    ck_assert_int_eq(def.threads, 3);
    double fitness[3][8];
    for (int t = 1; t <= 3; t++) {
        def.threads = t;
        neatm_population *pop = neatm_population_create(&def, 5);
        neatm_population_evaluate(pop, spec.task->evaluate, neatm_spec_params(&spec));
        for (int i = 0; i < 8; i++)
            fitness[t - 1][i] = neatm_population_genome(pop, i)->fitness;
        neatm_population_destroy(pop);
    }
    for (int i = 0; i < 8; i++) {
        ck_assert(fitness[0][i] == fitness[1][i]);
        ck_assert(fitness[0][i] == fitness[2][i]);
    }
    def.threads = -1;
    ck_assert_ptr_null(neatm_population_create(&def, 5));
    remove_tree(dir);
    free(dir);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("experiment");
    TCase *tc = tcase_create("experiment");
    tcase_set_timeout(tc, 100);
    tcase_add_test(tc, same_seed_same_results_for_any_thread_count);
    tcase_add_test(tc, threads_are_the_populations_own);
    tcase_add_test(tc, summary_counts_evaluations_up_to_the_first_solution);
    tcase_add_test(tc, a_run_records_each_generations_species);
    tcase_add_test(tc, a_run_reports_what_its_population_did);
    tcase_add_test(tc, a_stop_request_keeps_only_finished_runs);
    tcase_add_test(tc, a_run_records_the_commit_that_finished_it);
    tcase_add_test(tc, a_stop_in_a_runs_last_generation_ends_the_experiment_after_that_run);
    tcase_add_test(tc, a_folder_in_use_is_refused);
    tcase_add_test(tc, a_huge_generation_cap_costs_only_the_generations_made);
    tcase_add_test(tc, mkdirs_makes_folders_and_refuses_what_is_none);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
