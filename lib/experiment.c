/* The experiment runner: spec -> (method, run) jobs -> populations -> files. */
#include "neatm/experiment.h"
#include "neatm/neatm.h"
#include "results.h"
#include "task.h"
#include "util.h"

#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <unistd.h>

neatm_neat_def neatm_experiment_def(const neatm_spec *spec, neatm_method method)
{
    const task_ops *task = task_for(spec->task);
    neatm_neat_def def = spec->neat;
    def.n_inputs = task->n_inputs;
    def.n_outputs = task->n_outputs;
    if (spec->task != NEATM_TASK_GATHERING)
        return def;
    def.trials = spec->epochs;
    def.morph = spec->neatm;
    if (method == NEATM_METHOD_NEATM) {
        def.morph.mode = NEATM_MORPH_EVOLVE;
        def.initial_density = spec->neatm_initial_density;
        return def;
    }
    /* NEAT evolves controllers for the fixed Khepera III-like body, fully connected. */
    neatm_morphology body = neatm_khepera_morphology();
    neatm_morph_fix_body(&def.morph, &body);
    return def;
}

void neatm_morph_fix_body(neatm_morph_def *m, const neatm_morphology *body)
{
    m->mode = NEATM_MORPH_FIXED;
    m->n_fixed = body->n_sensors;
    for (int s = 0; s < body->n_sensors; s++) {
        m->fixed[s].type = body->sensors[s].type;
        m->fixed[s].bearing = body->sensors[s].bearing;
        m->fixed[s].orientation = body->sensors[s].orientation;
    }
    for (int t = 0; t < 2; t++) {
        m->fixed_fov[t] = body->fov[t];
        m->fixed_range[t] = body->range[t];
    }
}

int neatm_spec_threads(const neatm_spec *spec)
{
#ifdef _OPENMP
    return spec->threads > 0 ? spec->threads : omp_get_num_procs();
#else
    return 1; /* built without OpenMP: one thread, the same results */
#endif
}


static int better_champion(const neatm_genome *g, const neatm_genome *than)
{
    if (g->solved != than->solved)
        return g->solved;
    return g->fitness > than->fitness;
}

static void summarize_generation(const neatm_population *pop, generation_row *row)
{
    int n = neatm_population_size(pop);
    double *fit = neatm_xmalloc((size_t)n * sizeof *fit);
    double sum = 0.0, hidden = 0.0, conns = 0.0, sensors[2] = {0, 0};
    int solved = 0;
    for (int i = 0; i < n; i++) {
        const neatm_genome *g = neatm_population_genome(pop, i);
        fit[i] = g->fitness;
        sum += g->fitness;
        hidden += neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN);
        conns += neatm_genome_count_enabled(g);
        solved += g->solved;
        for (int s = 0; s < g->n_sensors; s++)
            sensors[g->sensors[s].type] += 1.0;
    }
    const neatm_genome *best = neatm_population_genome(pop, neatm_population_best_index(pop));
    for (int t = 0; t < 2; t++) {
        row->mean_sensors[t] = sensors[t] / n;
        row->best_sensors[t] = 0;
        for (int s = 0; s < best->n_sensors; s++)
            row->best_sensors[t] += best->sensors[s].type == t;
        row->best_fov[t] = best->n_sensors ? best->fov[t] : 0.0;
        row->best_range[t] = best->n_sensors ? best->range[t] : 0.0;
    }
    row->generation = neatm_population_generation(pop);
    row->best_fitness = best->fitness;
    row->best_score = best->score;
    row->best_hidden = neatm_genome_count_nodes(best, NEATM_NODE_HIDDEN);
    row->mean_fitness = sum / n;
    row->median_fitness = median_of(fit, n);
    row->species = neatm_population_species_count(pop);
    row->mean_hidden = hidden / n;
    row->mean_connections = conns / n;
    row->solved = solved;
    free(fit);
}

/* DIR/METHOD/run-NN, newly allocated. */
static char *run_dir(const char *out_dir, const neatm_spec *spec, int method, int run)
{
    char leaf[64];
    snprintf(leaf, sizeof leaf, "%s/run-%02d", neatm_method_name(spec->methods[method]), run);
    return neatm_path_join(out_dir, leaf);
}

/* The record last: a run folder with run.txt is complete. */
static int save_run_files(const char *dir, const run_state *st, const run_record *rec,
                          const char *method)
{
    if (neatm_mkdirs(dir))
        return -1;
    char *csv = neatm_path_join(dir, "generations.csv");
    char *genome = neatm_path_join(dir, "champion.genome");
    char *record = neatm_path_join(dir, "run.txt");
    int rc = write_generations_csv(csv, st->rows, st->n_rows);
    if (rc == 0 && st->has_champion)
        rc = neatm_genome_save(st->champion, genome);
    if (rc == 0)
        rc = write_run_record(record, rec, method);
    free(csv);
    free(genome);
    free(record);
    return rc;
}

/* A process killed while writing leaves NAME.tmp.PID files behind (the real files are
 * whole): a resume clears them. */
static void remove_stale_temporaries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strstr(e->d_name, ".tmp.")) {
            char *path = neatm_path_join(dir, e->d_name);
            remove(path);
            free(path);
        }
    }
    closedir(d);
}

static uint64_t run_seed(const neatm_spec *spec, int method, int run)
{
    return neatm_seed_derive(spec->seed, (uint64_t)spec->methods[method], (uint64_t)run, 0);
}

/* One (method, run). Returns NEATM_RUN_OK, or NEATM_RUN_INTERRUPTED with the record unset. */
static int run_one(const neatm_spec *spec, const neatm_run_options *opt, int method, int run,
                   int job, double t_start, run_record *rec, int *io_failed)
{
    const task_ops *task = task_for(spec->task);
    const char *method_name = neatm_method_name(spec->methods[method]);
    neatm_neat_def def = neatm_experiment_def(spec, spec->methods[method]);
    uint64_t seed = run_seed(spec, method, run);
    char *dir = run_dir(opt->out_dir, spec, method, run);
    char *checkpoint = neatm_path_join(dir, "checkpoint");
    neatm_population *pop = NULL;
    run_state st;
    memset(&st, 0, sizeof st);
    st.rows = neatm_xmalloc((size_t)spec->generations * sizeof *st.rows);
    st.generation_ms = neatm_xmalloc((size_t)spec->generations * sizeof *st.generation_ms);
    st.champion = neatm_genome_create();
    memset(rec, 0, sizeof *rec);
    rec->method = method;
    rec->run = run;
    rec->seed = seed;
    rec->solve_generation = -1;
    rec->best_fitness = -1.0;

    long long evaluations = 0;
    if (opt->resume)
        remove_stale_temporaries(dir);
    char err[600];
    const char *failed = "cannot resume";
    if (opt->resume && access(checkpoint, F_OK) == 0) {
        checkpoint_load(checkpoint, &def, spec->generations, &st, rec, &evaluations, &pop, err,
                        sizeof err);
    } else if (!(pop = neatm_population_create(&def, seed))) {
        failed = "bad NEAT definition"; /* a valid spec makes a valid def: a bug, said plainly */
        neatm_neat_def_check(&def, err, sizeof err);
    }
    if (!pop) {
        if (opt->message)
            snprintf(opt->message, opt->message_size, "%s: %s", failed, err);
        free(st.rows);
        free(st.generation_ms);
        neatm_genome_destroy(st.champion);
        free(dir);
        free(checkpoint);
        return NEATM_RUN_BAD_INPUT;
    }
    if (neatm_mkdirs(dir))
        *io_failed = 1;
    /* Wall time goes on from where a resumed run stopped. */
    double run_start = neatm_now() - (st.n_rows ? st.rows[st.n_rows - 1].wall_seconds : 0.0);
    int interrupted = 0;
    for (int gen = st.n_rows; gen < spec->generations; gen++) {
        double t0 = neatm_now();
        neatm_population_evaluate(pop, task->evaluate, (void *)&spec->sim);
        int size = neatm_population_size(pop);
        for (int i = 0; i < size && !rec->solved; i++) {
            const neatm_genome *g = neatm_population_genome(pop, i);
            if (g->solved) {
                rec->solved = 1;
                rec->evaluations = evaluations + i + 1;
                rec->solve_generation = gen;
                rec->solution_hidden = neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN);
            }
        }
        evaluations += size;
        for (int i = 0; i < size; i++) {
            const neatm_genome *g = neatm_population_genome(pop, i);
            if (!st.has_champion || better_champion(g, st.champion)) {
                neatm_genome_copy(st.champion, g);
                st.has_champion = 1;
            }
        }
        generation_row *row = &st.rows[st.n_rows];
        summarize_generation(pop, row);
        if (row->best_fitness > rec->best_fitness) {
            rec->best_fitness = row->best_fitness;
            rec->best_generation = gen;
            rec->best_score = row->best_score;
        }
        rec->final_mean_fitness = row->mean_fitness;
        int last = gen + 1 == spec->generations || (rec->solved && spec->stop_when_solved);
        if (!last)
            neatm_population_reproduce(pop);
        double t1 = neatm_now();
        row->evaluations = evaluations;
        row->generation_seconds = t1 - t0;
        row->wall_seconds = t1 - run_start;
        st.generation_ms[st.n_rows] = 1000.0 * (t1 - t0);
        st.n_rows++;
        rec->generations = st.n_rows;
        /* After every generation but the last: what a resume starts from. */
        if (!last && checkpoint_save(checkpoint, method_name, &st, rec, evaluations, pop))
            *io_failed = 1;

        if (opt->progress) {
            neatm_progress p;
            p.method = neatm_method_name(spec->methods[method]);
            p.run = run;
            p.runs = spec->runs;
            p.job = job;
            p.jobs = opt->only_method ? 1 : spec->runs * spec->n_methods;
            p.generation = gen;
            p.generations = spec->generations;
            p.best_fitness = rec->best_fitness;
            p.solved = rec->solved;
            p.run_finished = last;
            p.elapsed_seconds = neatm_now() - t_start;
            opt->progress(opt->progress_ctx, &p);
        }
        /* A stop (Ctrl-C, or asked for by the progress callback) takes effect here, after a
         * finished generation and its checkpoint; a run at its last generation completes. */
        interrupted = !last && opt->stop && *opt->stop;
        if (last || interrupted)
            break;
    }
    if (!rec->solved)
        rec->evaluations = evaluations;
    double *ms_copy = neatm_xmalloc((size_t)st.n_rows * sizeof *ms_copy);
    memcpy(ms_copy, st.generation_ms, (size_t)st.n_rows * sizeof *ms_copy);
    rec->ms_per_generation = median_of(ms_copy, st.n_rows);
    free(ms_copy);

    if (!interrupted) {
        if (save_run_files(dir, &st, rec, method_name))
            *io_failed = 1;
        else
            remove(checkpoint); /* run.txt now says the run is complete */
    }
    free(dir);
    free(checkpoint);
    free(st.rows);
    free(st.generation_ms);
    neatm_genome_destroy(st.champion);
    neatm_population_destroy(pop);
    return interrupted ? NEATM_RUN_INTERRUPTED : NEATM_RUN_OK;
}

static int write_resolved_spec(const char *out_dir, const neatm_spec *spec, int threads)
{
    char *path = neatm_path_join(out_dir, "spec.resolved.yaml");
    neatm_atomic_file af;
    int rc = neatm_atomic_open(&af, path);
    free(path);
    if (rc)
        return -1;
    neatm_spec resolved = *spec;
    resolved.threads = threads;
    fprintf(af.fp, "# neatm %s: the resolved spec '%s', every default filled in\n",
            NEATM_VERSION, spec->name);
    neatm_spec_write(&resolved, af.fp);
    return neatm_atomic_commit(&af);
}

/* A run folder with a run.txt of this spec's seed for that run is finished. */
static int run_finished(const neatm_spec *spec, const char *out_dir, int method, int run)
{
    char *dir = run_dir(out_dir, spec, method, run);
    char *record = neatm_path_join(dir, "run.txt");
    char name[64], err[512];
    run_record rec;
    int finished = read_run_record(record, &rec, name, sizeof name, err, sizeof err) == 0 &&
                   rec.seed == run_seed(spec, method, run);
    free(dir);
    free(record);
    return finished;
}

/* Resuming under a different spec would mix two experiments: refuse, naming what changed
 * (runs, generations and threads may change). */
static int check_resumable(const neatm_spec *spec, const neatm_run_options *opt)
{
    char *path = neatm_path_join(opt->out_dir, "spec.resolved.yaml");
    neatm_spec old;
    neatm_diag diag = {0, NULL};
    int rc = 0;
    if (access(path, F_OK) == 0) {
        if (neatm_spec_load(path, NULL, 0, &old, &diag)) {
            if (opt->message)
                snprintf(opt->message, opt->message_size, "cannot resume: %s does not load (%s)",
                         path, diag.count ? diag.messages[0] : "?");
            rc = -1;
        } else {
            static const char *const may_change[] = {"runs", "generations", "threads", NULL};
            char changed[1024];
            if (neatm_spec_diff(&old, spec, may_change, changed, sizeof changed) > 0) {
                if (opt->message)
                    snprintf(opt->message, opt->message_size,
                             "cannot resume: the spec changed since the run started (%s); only "
                             "runs, generations and threads may change", changed);
                rc = -1;
            }
        }
        neatm_diag_free(&diag);
    }
    free(path);
    return rc;
}

int neatm_experiment_summarize(const neatm_spec *spec, const char *dir, int threads)
{
    int jobs = spec->runs * spec->n_methods, n = 0, n_ms = 0, rc = 0;
    run_record *records = neatm_xcalloc((size_t)(jobs ? jobs : 1), sizeof *records);
    double *all_ms = NULL;
    for (int m = 0; m < spec->n_methods; m++) {
        for (int r = 0; r < spec->runs; r++) {
            char *folder = run_dir(dir, spec, m, r);
            char *record = neatm_path_join(folder, "run.txt");
            char *csv = neatm_path_join(folder, "generations.csv");
            char method[64], err[512];
            run_record rec;
            memset(&rec, 0, sizeof rec);
            /* Only complete runs of this spec count: a folder left by another seed does not. */
            if (read_run_record(record, &rec, method, sizeof method, err, sizeof err) == 0 &&
                rec.seed == run_seed(spec, m, r)) {
                rec.method = m;
                records[n++] = rec;
                double *ms;
                int k = read_generation_ms(csv, &ms);
                if (k > 0) {
                    all_ms = neatm_xrealloc(all_ms, (size_t)(n_ms + k) * sizeof *all_ms);
                    memcpy(all_ms + n_ms, ms, (size_t)k * sizeof *ms);
                    n_ms += k;
                }
                free(ms);
            }
            free(folder);
            free(record);
            free(csv);
        }
    }
    char *path = neatm_path_join(dir, "summary.json");
    if (write_summary_json(path, spec, threads, records, n, all_ms, n_ms, dir))
        rc = -1;
    free(path);
    free(records);
    free(all_ms);
    return rc;
}

int neatm_experiment_run(const neatm_spec *spec, const neatm_run_options *opt)
{
    int threads = neatm_spec_threads(spec);
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    if (opt->resume && check_resumable(spec, opt))
        return NEATM_RUN_BAD_INPUT;
    if (opt->resume)
        remove_stale_temporaries(opt->out_dir);
    if (neatm_mkdirs(opt->out_dir) || write_resolved_spec(opt->out_dir, spec, threads))
        return NEATM_RUN_IO_ERROR;

    int done = 0, status = NEATM_RUN_OK, io_failed = 0;
    double t_start = neatm_now();
    for (int m = 0; m < spec->n_methods && status == NEATM_RUN_OK; m++) {
        const char *name = neatm_method_name(spec->methods[m]);
        if (opt->only_method && strcmp(opt->only_method, name) != 0)
            continue;
        for (int r = 0; r < spec->runs && status == NEATM_RUN_OK; r++) {
            if (opt->only_method && r != opt->only_run)
                continue;
            run_record rec;
            if (opt->resume && run_finished(spec, opt->out_dir, m, r)) {
                done++;
                continue;
            }
            status = run_one(spec, opt, m, r, done, t_start, &rec, &io_failed);
            if (status == NEATM_RUN_OK)
                done++;
        }
    }
    if (neatm_experiment_summarize(spec, opt->out_dir, threads))
        io_failed = 1;
    if (io_failed)
        return NEATM_RUN_IO_ERROR;
    return status;
}
