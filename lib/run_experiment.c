/* The experiment runner: spec -> (method, run) jobs -> populations -> files. */
#include "genome_internal.h"
#include "neatm/experiment.h"
#include "neatm/neatm.h"
#include "run_checkpoint_policy.h"
#include "run_folder.h"
#include "run_progress.h"
#include "run_results.h"
#include "util.h"

#ifdef _OPENMP
#include <omp.h>
#endif
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

neatm_neat_def neatm_experiment_def(const neatm_spec *spec, neatm_method method)
{
    const neatm_task *task = spec->task;
    neatm_neat_def def = spec->neat;
    /* 0 stays 0: how many of the cores a generation uses is the backend's choice. */
    def.threads = spec->threads;
    def.n_inputs = task->n_inputs;
    def.n_outputs = task->n_outputs;
    if (task->configure)
        task->configure(neatm_spec_params_const(spec), method, &def);
    return def;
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

/* The task's solution test on a genome, through a fresh network of the run's kind. */
static int passes_solution_test(const neatm_task *task, const neatm_neat_def *def,
                                const neatm_spec *spec, const neatm_genome *g)
{
    neatm_network *net = neatm_network_compile_for(def, g);
    int passed = task->solution_test(neatm_spec_params_const(spec), net, g);
    neatm_network_destroy(net);
    return passed;
}

/* A run is a team (docs/model.md 11) of one role or more, evolved by cooperative
 * coevolution: one population a role, role 0's the run's own. A homogeneous run is the team
 * of one, and every step below is the same for it. */
static neatm_population *role_population(const run_state *st, neatm_population *pop, int k)
{
    return k == 0 ? pop : st->role_pop[k];
}

static uint64_t role_seed(uint64_t run_seed, int role)
{
    /* Role 0 has the run's own seed: with one role, the run is the homogeneous one. */
    return role == 0 ? run_seed
                     : neatm_seed_derive(run_seed, 0x726f6c65ull /* "role" */, (uint64_t)role, 0);
}

static int roles_of(const neatm_spec *spec)
{
    return spec->task->roles ? spec->task->roles(neatm_spec_params_const(spec)) : 1;
}

/* A run's state before its populations (they come from creation or a checkpoint): the
 * champion, and room for its team and the collaborators. */
static void run_state_start(run_state *st, int roles)
{
    memset(st, 0, sizeof *st);
    st->champion = neatm_genome_create();
    st->n_roles = roles;
    for (int k = 0; k < roles; k++) {
        st->team[k] = neatm_genome_create();
        st->collaborator[k] = neatm_genome_create();
    }
}

static void run_state_end(run_state *st)
{
    for (int k = 0; k < NEATM_MAX_BODIES; k++) {
        neatm_genome_destroy(st->team[k]);
        neatm_genome_destroy(st->collaborator[k]);
        neatm_population_destroy(st->role_pop[k]);
    }
    neatm_genome_destroy(st->champion);
    free(st->rows);
    free(st->generation_ms);
    free(st->species);
    free(st->species_generation);
}

/* The other roles' populations, each from its own seed; generation 0's collaborators are
 * each population's first genome. */
static void create_roles(run_state *st, const neatm_neat_def *def, uint64_t seed,
                         neatm_population *pop)
{
    for (int k = 1; k < st->n_roles; k++)
        st->role_pop[k] = neatm_population_create(def, role_seed(seed, k));
    for (int k = 0; k < st->n_roles; k++)
        neatm_genome_copy(st->collaborator[k],
                          neatm_population_genome(role_population(st, pop, k), 0));
}

/* Each role's population, each member in a team with the other roles' collaborators: the
 * populations are evaluated one after another, each with its own (genome, trial) jobs. A
 * team of one has no collaborators: the task's own evaluate plays it, on its parameters. */
static void evaluate_roles(const neatm_spec *spec, const neatm_neat_def *def, run_state *st,
                           neatm_population *pop, uint64_t seed)
{
    for (int k = 0; k < st->n_roles; k++) {
        neatm_team_ctx ctx;
        ctx.params = neatm_spec_params_const(spec);
        ctx.role = k;
        ctx.n_roles = st->n_roles;
        ctx.members = (const neatm_genome *const *)st->collaborator;
        ctx.run_seed = seed;
        ctx.def = def;
        neatm_population *p = role_population(st, pop, k);
        if (st->n_roles == 1)
            neatm_population_evaluate(p, spec->task->evaluate, (void *)ctx.params);
        else
            neatm_population_evaluate(p, spec->task->evaluate_team, &ctx);
    }
}

/* The next generation's collaborators: each role's best of this one. */
static void choose_collaborators(run_state *st, neatm_population *pop)
{
    for (int k = 0; k < st->n_roles; k++) {
        const neatm_population *p = role_population(st, pop, k);
        neatm_genome_copy(st->collaborator[k],
                          neatm_population_genome(p, neatm_population_best_index(p)));
    }
}

/* A generation's row: the counts over every role's members, the best (and its body
 * columns) of the best team, i.e. of the role whose best member scored highest (the lowest
 * such role on a tie), then each role's best fitness and sensors when the columns list the
 * roles (a team of one is the run's own row). */
static void summarize_generation(const neatm_spec *spec, const run_columns *cols,
                                 const run_state *st, neatm_population *pop,
                                 generation_row *row)
{
    int roles = st->n_roles, n = neatm_population_size(pop), best_role = 0;
    double *fit = neatm_xmalloc((size_t)(n * roles) * sizeof *fit);
    double sum = 0.0, hidden = 0.0, conns = 0.0, best_fitness = 0.0;
    int solved = 0, species = 0;
    for (int k = 0; k < roles; k++) {
        const neatm_population *p = role_population(st, pop, k);
        for (int i = 0; i < n; i++) {
            const neatm_genome *g = neatm_population_genome(p, i);
            fit[k * n + i] = g->fitness;
            sum += g->fitness;
            hidden += neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN);
            conns += neatm_genome_count_enabled(g);
            solved += g->solved;
        }
        species += neatm_population_species_count(p);
        const neatm_genome *b = neatm_population_genome(p, neatm_population_best_index(p));
        if (k == 0 || b->fitness > best_fitness) {
            best_fitness = b->fitness;
            best_role = k;
        }
        if (k < cols->n_listed_roles) {
            row->extra[cols->first_role_column + RUN_ROLE_COLUMNS * k] = b->fitness;
            row->extra[cols->first_role_column + RUN_ROLE_COLUMNS * k + 1] = b->body.n_sensors;
        }
    }
    const neatm_population *bp = role_population(st, pop, best_role);
    const neatm_genome *best = neatm_population_genome(bp, neatm_population_best_index(bp));
    row->generation = neatm_population_generation(pop);
    row->best_fitness = best->fitness;
    row->best_score = best->score;
    row->best_hidden = neatm_genome_count_nodes(best, NEATM_NODE_HIDDEN);
    row->mean_fitness = sum / (n * roles);
    row->median_fitness = median_of(fit, n * roles);
    row->species = species;
    row->mean_hidden = hidden / (n * roles);
    row->mean_connections = conns / (n * roles);
    row->solved = solved;
    run_columns_fill(cols, spec->task, neatm_spec_params_const(spec), bp, row);
    free(fit);
}

/* DIR/METHOD/run-NN, newly allocated. */
static char *run_dir_named(const char *out_dir, const char *method, int run)
{
    char leaf[64];
    snprintf(leaf, sizeof leaf, "%s/run-%02d", method, run);
    return neatm_path_join(out_dir, leaf);
}

/* The same for the spec's method m. */
static char *run_dir(const char *out_dir, const neatm_spec *spec, int method, int run)
{
    return run_dir_named(out_dir, neatm_method_name(spec->methods[method]), run);
}

#define LOCK_NAME ".neatm-lock"

/* Results already in the folder are refused, or deleted with force (run_folder.h). */
static int claim_results_folder(const neatm_run_options *opt)
{
    char *only = opt->only_method ? run_dir_named(opt->out_dir, opt->only_method, opt->only_run)
                                  : NULL;
    int status = run_folder_claim(opt->out_dir, only, opt->force, opt->status);
    free(only);
    return status;
}

/* The keys a resume may change: the fingerprint and the changed-spec check leave them out. */
static const char *const may_change[] = {"runs", "generations", "threads",
                                         "checkpoint_generations", "checkpoint_seconds", NULL};

static int is_key_line(const char *line, const char *const *keys)
{
    for (int k = 0; keys[k]; k++) {
        size_t n = strlen(keys[k]);
        if (strncmp(line, keys[k], n) == 0 && line[n] == ':')
            return 1;
    }
    return 0;
}

/* Keys added after folders and checkpoints carried fingerprints (issue 25): at their
 * defaults, which do what the code did before them, their lines are left out, so a run begun
 * before they existed still resumes. */
static const char *const later_keys[] = {
    "  solution_candidate: best\n", "  crossover_average: 0\n",
    "  weights_after_failed_structure: true\n", "  elitism_by_offspring: false\n",
    "  representative_champion: false\n", "  bias_value: 1\n", "  split_old_below: 15\n",
    "  species_target: 0\n", "  compat_adjust: 0.3\n",
    /* issue 20's second reading of the authors' code */
    "orders: per_generation\n", "  elite_share: 0\n", "  reevaluate_elites: true\n", NULL};

static int is_later_default(const char *line, size_t n)
{
    for (int k = 0; later_keys[k]; k++)
        if (strlen(later_keys[k]) == n && strncmp(line, later_keys[k], n) == 0)
            return 1;
    return 0;
}

/* A key of a sensor type beyond the paper's (neatm.start_NAME, neatm.add_NAME,
 * neatm.NAME_weight_sigma) at its row's default: a spec that does not use the type keeps the
 * fingerprint it had before the type existed. */
static int is_later_type_default(const char *line)
{
    char key[64], want[64];
    double value;
    if (sscanf(line, "  %63[a-z_]: %lf", key, &value) != 2)
        return 0;
    for (int t = NEATM_PAPER_SENSOR_TYPES; t < neatm_sensor_type_count(); t++) {
        const neatm_sensor_type_info *row = neatm_sensor_types(t);
        snprintf(want, sizeof want, "start_%s", row->name);
        if (strcmp(key, want) == 0)
            return value == row->start;
        snprintf(want, sizeof want, "add_%s", row->name);
        if (strcmp(key, want) == 0)
            return value == row->add;
        snprintf(want, sizeof want, "%s_weight_sigma", row->name);
        if (strcmp(key, want) == 0)
            return value == row->weight_sigma;
    }
    return 0;
}

/* FNV-1a of the spec as neatm_spec_write puts it, without the (top-level) lines of the keys
 * that may change: what every checkpoint and run.txt carries, so that a folder's runs are
 * known to be of one experiment even without spec.resolved.yaml. */
uint64_t neatm_spec_fingerprint(const neatm_spec *spec)
{
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem)
        neatm_out_of_memory(0); /* open_memstream fails only for want of memory */
    neatm_spec_write(spec, mem);
    fclose(mem);
    uint64_t h = NEATM_FNV_OFFSET;
    for (const char *line = text; *line;) {
        const char *end = strchr(line, '\n');
        size_t n = end ? (size_t)(end - line) + 1 : strlen(line);
        if (!is_key_line(line, may_change) && !is_later_default(line, n) &&
            !is_later_type_default(line))
            h = neatm_fnv1a(h, line, n);
        line += n;
    }
    free(text);
    return h;
}

/* A failed write ends the experiment at once, naming the file and the system's reason. */
static int write_failed(const neatm_run_options *opt, const char *path)
{
    int reason = errno ? errno : EIO;
    neatm_status_set(opt->status, NEATM_STATUS_IO, "cannot write %s: %s", path, strerror(reason));
    return NEATM_STATUS_IO;
}

/* The champion's team, role 0 first: a team of one's is the champion itself (whose file is a
 * lone genome's, as every homogeneous run's has been). */
static neatm_genome *const *champion_team(const run_state *st)
{
    return st->n_roles > 1 ? st->team : &st->champion;
}

/* The record last: a run folder with run.txt is complete, and run.txt holds the checksums of
 * the files written before it. */
static int save_run_files(const char *dir, const run_columns *cols, const run_state *st,
                          run_record *rec, const char *method, const neatm_run_options *opt)
{
    if (neatm_mkdirs(dir))
        return write_failed(opt, dir);
    char *csv = neatm_path_join(dir, "generations.csv");
    char *species = neatm_path_join(dir, "species.csv");
    char *genome = neatm_path_join(dir, "champion.genome");
    char *record = neatm_path_join(dir, "run.txt");
    const char *failed = NULL;
    rec->has_champion = st->has_champion;
    if (st->species_unknown)
        remove(species); /* resumed from an older neatm's checkpoint: no species before it */
    if (write_generations_csv(csv, cols, st->rows, st->n_rows, &rec->csv_checksum))
        failed = csv;
    else if (!st->species_unknown && write_species_csv(species, st))
        failed = species;
    else if (st->has_champion &&
             save_champion_team(genome, champion_team(st), st->n_roles, &rec->champion_checksum))
        failed = genome;
    else if (write_run_record(record, rec, method))
        failed = record;
    int rc = failed ? write_failed(opt, failed) : NEATM_STATUS_OK;
    free(csv);
    free(species);
    free(genome);
    free(record);
    return rc;
}

uint64_t neatm_experiment_run_seed(const neatm_spec *spec, neatm_method method, int run)
{
    if (!spec)
        return 0;
    return neatm_seed_derive(spec->seed, (uint64_t)method, (uint64_t)run, 0);
}

static uint64_t run_seed(const neatm_spec *spec, int method, int run)
{
    return neatm_experiment_run_seed(spec, spec->methods[method], run);
}

/* One (method, run) under way: what its steps share. */
typedef struct run_job {
    const neatm_spec *spec;
    const neatm_run_options *opt;
    int method, run;
    int job;                     /* the runs finished before it, for progress */
    double t_start;              /* the experiment's start, for progress */
    const char *method_name;
    neatm_neat_def def;
    run_columns cols;
    uint64_t seed;
    char *dir, *checkpoint;
    run_state st;
    neatm_population *pop;       /* role 0's; the other roles' are in st.role_pop */
    run_record *rec;
    long long evaluations;
    checkpoint_policy every;
    double run_start;            /* neatm_now() at the run's generation 0 (a resume's too) */
    double generation_end;       /* neatm_now() at the end of the last generation made */
} run_job;

static void run_job_start(run_job *j, const neatm_spec *spec, const neatm_run_options *opt,
                          int method, int run, uint64_t fingerprint, run_record *rec)
{
    memset(j, 0, sizeof *j);
    j->spec = spec;
    j->opt = opt;
    j->method = method;
    j->run = run;
    j->method_name = neatm_method_name(spec->methods[method]);
    j->def = neatm_experiment_def(spec, spec->methods[method]);
    j->seed = run_seed(spec, method, run);
    j->dir = run_dir(opt->out_dir, spec, method, run);
    j->checkpoint = neatm_path_join(j->dir, "checkpoint");
    run_state_start(&j->st, roles_of(spec));
    j->cols = run_columns_of(spec->task, &j->def);
    run_columns_add_roles(&j->cols, j->st.n_roles);
    j->rec = rec;
    memset(rec, 0, sizeof *rec);
    rec->method = method;
    rec->run = run;
    rec->seed = j->seed;
    rec->spec_fingerprint = fingerprint;
    rec->solve_generation = -1;
    rec->best_fitness = -1.0;
}

static void run_job_end(run_job *j)
{
    free(j->dir);
    free(j->checkpoint);
    run_state_end(&j->st);
    neatm_population_destroy(j->pop);
}

/* The populations: from the checkpoint with --resume, else new. NEATM_STATUS_INVALID (message
 * set) if the checkpoint does not load. */
static int resume_or_create(run_job *j)
{
    const neatm_run_options *opt = j->opt;
    neatm_status why = {0};
    const char *failed = "cannot resume";
    int code = NEATM_STATUS_INVALID;
    if (opt->resume && access(j->checkpoint, F_OK) == 0) {
        checkpoint_load(j->checkpoint, &j->def, &j->cols, j->spec->generations, &j->st, j->rec,
                        &j->evaluations, &j->pop, &why);
    } else if (!(j->pop = neatm_population_create(&j->def, j->seed))) {
        failed = "bad NEAT definition"; /* a valid spec makes a valid def: a bug, said plainly */
        code = NEATM_STATUS_INTERNAL;
        neatm_neat_def_check(&j->def, &why);
    } else {
        create_roles(&j->st, &j->def, j->seed, j->pop);
        if (!opt->mirror) {
            /* Started again from scratch: an older run.txt here no longer tells of this folder. */
            char *record = neatm_path_join(j->dir, "run.txt");
            remove(record);
            free(record);
        }
    }
    if (j->pop)
        return NEATM_STATUS_OK;
    neatm_status_fold_place(&why);
    neatm_status_set(opt->status, code, "%s: %s", failed, why.message);
    return code;
}

/* The solution test, or the evaluations' solved flags, on role k's evaluated population:
 * the first genome that passes is the run's solution (one genome a generation takes the
 * test, docs/model.md 6.23), and with a test it is the champion. */
static void look_for_solution(run_job *j, neatm_population *p, int gen)
{
    const neatm_task *task = j->spec->task;
    run_record *rec = j->rec;
    int size = neatm_population_size(p);
    int candidate = task->solution_test && !rec->solved ? neatm_population_solution_candidate(p)
                                                        : -1;
    for (int i = 0; i < size && !rec->solved; i++) {
        const neatm_genome *g = neatm_population_genome(p, i);
        if (task->solution_test ? i == candidate && passes_solution_test(task, &j->def, j->spec, g)
                                : g->solved) {
            rec->solved = 1;
            rec->evaluations = j->evaluations + i + 1;
            rec->solve_generation = gen;
            rec->solution_hidden = neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN);
            if (task->solution_test) { /* the solution is the run's champion */
                neatm_genome_copy(j->st.champion, g);
                j->st.champion->solved = 1;
                j->st.has_champion = 1;
            }
        }
    }
}

/* The champion so far against role k's members. A team's champion is the team that earned
 * its member's credit; each of its genomes carries that team's fitness, which a replay
 * checks (a team of one: the champion itself). */
static void keep_champion(run_state *st, const neatm_population *p, int k)
{
    for (int i = 0; i < neatm_population_size(p); i++) {
        const neatm_genome *g = neatm_population_genome(p, i);
        if (st->has_champion && !better_champion(g, st->champion))
            continue;
        neatm_genome_copy(st->champion, g);
        st->has_champion = 1;
        for (int r = 0; r < st->n_roles; r++) {
            neatm_genome_copy(st->team[r], r == k ? g : st->collaborator[r]);
            st->team[r]->fitness = g->fitness;
            st->team[r]->score = g->score;
            st->team[r]->solved = g->solved;
        }
    }
}

/* The record's best so far, and whether gen is the run's last generation. */
static int note_generation(run_job *j, const generation_row *row, int gen)
{
    const neatm_spec *spec = j->spec;
    run_record *rec = j->rec;
    if (row->best_fitness > rec->best_fitness) {
        rec->best_fitness = row->best_fitness;
        rec->best_generation = gen;
        rec->best_score = row->best_score;
    }
    rec->final_mean_fitness = row->mean_fitness;
    /* stop_at_fitness: the authors' runs stopped at a best score of 110 (Main.java:103). */
    int reached = spec->stop_at_fitness > 0.0 && row->best_fitness >= spec->stop_at_fitness;
    return gen + 1 == spec->generations || (rec->solved && spec->stop_when_solved) || reached;
}

/* One generation, from evaluation to the next one's breeding (none after the last): its row
 * is st.rows[st.n_rows - 1], its species from *first_species on. Returns whether it was
 * the last. */
static int run_generation(run_job *j, int gen, int *first_species)
{
    run_state *st = &j->st;
    double t0 = neatm_now();
    evaluate_roles(j->spec, &j->def, st, j->pop, j->seed);
    for (int k = 0; k < st->n_roles; k++) {
        neatm_population *p = role_population(st, j->pop, k);
        look_for_solution(j, p, gen);
        j->evaluations += neatm_population_evaluated(p);
        keep_champion(st, p, k);
    }
    generation_row *row = run_state_reserve_row(st);
    summarize_generation(j->spec, &j->cols, st, j->pop, row);
    *first_species = st->n_species;
    for (int k = 0; k < st->n_roles; k++)
        run_state_add_species(st, role_population(st, j->pop, k), k, gen);
    choose_collaborators(st, j->pop);
    int last = note_generation(j, row, gen);
    for (int k = 0; k < st->n_roles && !last; k++)
        neatm_population_reproduce(role_population(st, j->pop, k));
    double t1 = j->generation_end = neatm_now();
    row->evaluations = j->evaluations;
    row->generation_seconds = t1 - t0;
    row->wall_seconds = t1 - j->run_start;
    st->generation_ms[st->n_rows] = 1000.0 * (t1 - t0);
    st->n_rows++;
    j->rec->generations = st->n_rows;
    return last;
}

static int save_checkpoint(run_job *j)
{
    if (checkpoint_save(j->checkpoint, j->method_name, &j->cols, &j->st, j->rec, j->evaluations,
                        j->pop))
        return write_failed(j->opt, j->checkpoint);
    return NEATM_STATUS_OK;
}

/* After a generation but the last, as often as the spec says: what a resume starts from (a
 * mirror writes nothing). *saved: whether it was written. */
static int checkpoint_if_due(run_job *j, int gen, int last, int *saved)
{
    *saved = !last && !j->opt->mirror && checkpoint_policy_due(&j->every, gen, j->generation_end);
    if (!*saved)
        return NEATM_STATUS_OK;
    int status = save_checkpoint(j);
    if (status == NEATM_STATUS_OK)
        checkpoint_policy_written(&j->every, j->generation_end);
    return status;
}

static void report_progress(const run_job *j, int gen, int last, int first_species)
{
    const neatm_run_options *opt = j->opt;
    const run_state *st = &j->st;
    const generation_row *row = &st->rows[st->n_rows - 1];
    neatm_progress p;
    p.method = j->method_name;
    p.run = j->run;
    p.runs = j->spec->runs;
    p.job = j->job;
    p.jobs = opt->only_method ? 1 : j->spec->runs * j->spec->n_methods;
    p.generation = gen;
    p.generations = j->spec->generations;
    p.best_fitness = j->rec->best_fitness;
    p.solved = j->rec->solved;
    p.run_finished = last;
    p.elapsed_seconds = neatm_now() - j->t_start;
    run_progress_of_row(&p, row, &j->cols, j->spec->task->has_body);
    run_progress_of_species(&p, row, st->species + first_species, st->n_species - first_species);
    opt->progress(opt->progress_ctx, &p);
}

/* The generations from the first not yet made to the last, a stop or a failed write. */
static int run_generations(run_job *j, int *interrupted)
{
    const neatm_run_options *opt = j->opt;
    int status = !opt->mirror && neatm_mkdirs(j->dir) ? write_failed(opt, j->dir) : NEATM_STATUS_OK;
    /* Wall time goes on from where a resumed run stopped. */
    j->run_start = neatm_now() - (j->st.n_rows ? j->st.rows[j->st.n_rows - 1].wall_seconds : 0.0);
    j->every = checkpoint_policy_of(j->spec, neatm_now());
    for (int gen = j->st.n_rows; gen < j->spec->generations && status == NEATM_STATUS_OK; gen++) {
        int first_species, saved;
        int last = run_generation(j, gen, &first_species);
        status = checkpoint_if_due(j, gen, last, &saved);
        if (status != NEATM_STATUS_OK)
            break;
        if (opt->progress)
            report_progress(j, gen, last, first_species);
        /* A stop (Ctrl-C, or asked for by the progress callback) takes effect here, after a
         * finished generation and its checkpoint; a run at its last generation completes. */
        *interrupted = !last && opt->stop && *opt->stop;
        /* A stop always leaves the checkpoint of the generation just finished. */
        if (*interrupted && !saved && !opt->mirror)
            status = save_checkpoint(j);
        if (last || *interrupted)
            break;
    }
    return status;
}

/* The record's totals, then (a finished run, not a mirror) its files, run.txt last, and the
 * checkpoint gone. */
static int finish_run(run_job *j, int status, int interrupted)
{
    run_record *rec = j->rec;
    if (!rec->solved)
        rec->evaluations = j->evaluations;
    /* A run that failed before its first generation (its folder could not be made) has no
     * times, and no array of them. */
    if (j->st.n_rows > 0) {
        double *ms_copy = neatm_xmalloc((size_t)j->st.n_rows * sizeof *ms_copy);
        memcpy(ms_copy, j->st.generation_ms, (size_t)j->st.n_rows * sizeof *ms_copy);
        rec->ms_per_generation = median_of(ms_copy, j->st.n_rows);
        free(ms_copy);
    }
    if (status != NEATM_STATUS_OK || interrupted || j->opt->mirror)
        return status;
    status = save_run_files(j->dir, &j->cols, &j->st, rec, j->method_name, j->opt);
    if (status == NEATM_STATUS_OK)
        remove(j->checkpoint); /* run.txt now says the run is complete */
    return status;
}

/* One (method, run). Returns NEATM_STATUS_OK, NEATM_STATUS_INTERRUPTED with the record unset, or
 * the failure (message set): a checkpoint that does not load, the first write that fails. */
static int run_one(const neatm_spec *spec, const neatm_run_options *opt, int method, int run,
                   int job, double t_start, uint64_t fingerprint, run_record *rec)
{
    run_job j;
    run_job_start(&j, spec, opt, method, run, fingerprint, rec);
    j.job = job;
    j.t_start = t_start;
    int interrupted = 0;
    int status = resume_or_create(&j);
    if (status == NEATM_STATUS_OK) {
        status = run_generations(&j, &interrupted);
        status = finish_run(&j, status, interrupted);
    }
    run_job_end(&j);
    return status == NEATM_STATUS_OK && interrupted ? NEATM_STATUS_INTERRUPTED : status;
}

/* The first line of spec.resolved.yaml names the spec it was resolved from. */
static int write_resolved_spec(const char *path, const neatm_spec *spec, int threads)
{
    neatm_atomic_file af;
    if (neatm_atomic_open(&af, path))
        return -1;
    neatm_spec resolved = *spec;
    resolved.threads = threads;
    neatm_fprintf(af.fp, "# neatm %s: the resolved spec '", NEATM_VERSION);
    for (const char *c = spec->name; *c; c++)
        fputc((unsigned char)*c < 0x20 ? '?' : *c, af.fp); /* one line, whatever the name */
    neatm_fprintf(af.fp, "', every default filled in\n");
    neatm_spec_write(&resolved, af.fp);
    return neatm_atomic_commit(&af);
}

int neatm_experiment_spec(const char *dir, neatm_spec *spec, neatm_diag *diag)
{
    char *path = neatm_path_join(dir, "spec.resolved.yaml");
    int rc = neatm_spec_load(path, NULL, 0, spec, diag);
    char line[512];
    FILE *in = rc == 0 ? neatm_fopen_regular(path, NULL) : NULL;
    if (in && fgets(line, sizeof line, in)) {
        char *open = strchr(line, '\''), *close = strrchr(line, '\'');
        if (strncmp(line, "# neatm ", 8) == 0 && open && close > open)
            snprintf(spec->name, sizeof spec->name, "%.*s", (int)(close - open - 1), open + 1);
    }
    if (in)
        fclose(in);
    free(path);
    return rc;
}

/* Does rec (read from path, in the folder of (m, r)) belong to this spec's run (m, r)? */
static int check_identity(const neatm_spec *spec, uint64_t fingerprint, int m, int r,
                          const run_record *rec, const char *method, const char *path,
                          neatm_status *status)
{
    if (rec->spec_fingerprint != fingerprint) {
        neatm_error(status, "made by another spec (fingerprint %016llx, this spec's is %016llx)",
                    (unsigned long long)rec->spec_fingerprint, (unsigned long long)fingerprint);
        neatm_status_in_file(status, path);
        return -1;
    }
    if (strcmp(method, neatm_method_name(spec->methods[m])) != 0 || rec->run != r ||
        rec->seed != run_seed(spec, m, r)) {
        neatm_error(status, "belongs to another run (method, run number or seed differ)");
        neatm_status_in_file(status, path);
        return -1;
    }
    return 0;
}

/* Is (m, r) finished in out_dir: a run.txt of this spec for that run, with its files intact?
 * Returns 1 (and the record), 0 if there is no run.txt, -1 with the reason in status. */
static int finished_run(const neatm_spec *spec, uint64_t fingerprint, const char *out_dir,
                        int m, int r, run_record *rec, neatm_status *status)
{
    char *dir = run_dir(out_dir, spec, m, r);
    char *record = neatm_path_join(dir, "run.txt");
    struct stat st;
    int state = 0;
    if (lstat(record, &st) == 0 || errno != ENOENT) {
        char method[64];
        state = read_run_record(record, rec, method, sizeof method, status) == 0 &&
                        check_identity(spec, fingerprint, m, r, rec, method, record, status) == 0 &&
                        verify_run_files(dir, rec, status) == 0
                    ? 1
                    : -1;
    }
    free(dir);
    free(record);
    return state;
}

/* Resuming under a different spec would mix two experiments: refuse, naming what changed
 * (runs, generations and threads may change). */
static int check_resumable(const neatm_spec *spec, const neatm_run_options *opt)
{
    char *path = neatm_path_join(opt->out_dir, "spec.resolved.yaml");
    neatm_spec old;
    neatm_diag diag = {0};
    int rc = NEATM_STATUS_OK;
    if (access(path, F_OK) == 0) {
        if (neatm_experiment_spec(opt->out_dir, &old, &diag)) {
            char first[NEATM_STATUS_FILE_SIZE + NEATM_STATUS_MESSAGE_SIZE + 32] = "?";
            if (diag.count)
                neatm_status_format(&diag.records[0], first, sizeof first);
            rc = NEATM_STATUS_INVALID;
            neatm_status_set(opt->status, rc, "cannot resume: %s does not load (%s)", path,
                             first);
        } else {
            char changed[1024];
            if (neatm_spec_diff(&old, spec, may_change, changed, sizeof changed) > 0) {
                rc = NEATM_STATUS_INVALID;
                neatm_status_set(opt->status, rc,
                                 "cannot resume: the spec changed since the run started (%s); "
                                 "only runs, generations and threads may change", changed);
            }
        }
        neatm_diag_free(&diag);
    }
    free(path);
    return rc;
}

static int in_scope(const neatm_spec *spec, const neatm_run_options *opt, int m, int r)
{
    return !opt->only_method ||
           (strcmp(opt->only_method, neatm_method_name(spec->methods[m])) == 0 &&
            r == opt->only_run);
}

/* Does the checkpoint of (m, r) load, and is it this spec's? -1 with the reason if not. */
static int checkpoint_loads(const neatm_spec *spec, uint64_t fingerprint, int m, int r,
                            const char *checkpoint, neatm_status *status)
{
    neatm_neat_def def = neatm_experiment_def(spec, spec->methods[m]);
    run_state st;
    run_state_start(&st, roles_of(spec)); /* rows grow as the checkpoint is read */
    run_record rec;
    memset(&rec, 0, sizeof rec);
    rec.run = r;
    rec.seed = run_seed(spec, m, r);
    rec.spec_fingerprint = fingerprint;
    long long evaluations;
    neatm_population *pop = NULL;
    run_columns cols = run_columns_of(spec->task, &def);
    run_columns_add_roles(&cols, st.n_roles);
    int rc = checkpoint_load(checkpoint, &def, &cols, spec->generations, &st, &rec, &evaluations,
                             &pop, status);
    neatm_population_destroy(pop);
    run_state_end(&st);
    return rc;
}

/* A finished run that ran to a generation limit other than the spec's: a resume may change
 * `generations` for the runs still going, but a finished run keeps no population to go on
 * from, so the folder would hold runs of two lengths under one spec.resolved.yaml. A run that
 * ended early (solved under stop_when_solved, or at stop_at_fitness) fits any limit. */
static int finished_at_another_limit(const neatm_spec *spec, const run_record *rec)
{
    int ended_early = (rec->solved && spec->stop_when_solved) ||
                      (spec->stop_at_fitness > 0.0 && rec->best_fitness >= spec->stop_at_fitness);
    return rec->generations != spec->generations && !(ended_early && rec->generations < spec->generations);
}

/* Before a resume runs anything, every run folder it covers is finished and intact, has a
 * checkpoint of this spec that loads, or is not started: anything else (another
 * experiment's run, a corrupted file, a FIFO) refuses the whole resume. On the way, the
 * temporaries of dead neatm processes go. */
static int check_run_folders(const neatm_spec *spec, const neatm_run_options *opt,
                             uint64_t fingerprint)
{
    neatm_remove_dead_temporaries(opt->out_dir);
    int status = NEATM_STATUS_OK;
    for (int m = 0; m < spec->n_methods && status == NEATM_STATUS_OK; m++) {
        for (int r = 0; r < spec->runs && status == NEATM_STATUS_OK; r++) {
            if (!in_scope(spec, opt, m, r))
                continue;
            char *dir = run_dir(opt->out_dir, spec, m, r);
            char *checkpoint = neatm_path_join(dir, "checkpoint");
            neatm_status why = {0};
            run_record rec;
            struct stat st;
            neatm_remove_dead_temporaries(dir);
            int state = finished_run(spec, fingerprint, opt->out_dir, m, r, &rec, &why);
            if (state == 0 && (lstat(checkpoint, &st) == 0 || errno != ENOENT))
                state = checkpoint_loads(spec, fingerprint, m, r, checkpoint, &why);
            if (state == 1 && finished_at_another_limit(spec, &rec)) {
                status = NEATM_STATUS_INVALID;
                neatm_status_set(opt->status, status,
                                 "cannot resume with generations %d: %s finished at %d "
                                 "generations, and a finished run cannot go on (resume with "
                                 "--generations %d, or start the longer runs in another --out)",
                                 spec->generations, dir, rec.generations, rec.generations);
            }
            if (state < 0) {
                status = NEATM_STATUS_INVALID;
                neatm_status_fold_place(&why);
                neatm_status_set(opt->status, status,
                                 "cannot resume: %s (move %s away to run it again)", why.message,
                                 dir);
            }
            free(dir);
            free(checkpoint);
        }
    }
    return status;
}

int neatm_experiment_summarize(const neatm_spec *spec, const char *dir, int threads,
                               FILE *warnings, neatm_status *status)
{
    uint64_t fingerprint = neatm_spec_fingerprint(spec);
    int jobs = spec->runs * spec->n_methods, n = 0, n_ms = 0;
    run_record *records = neatm_xcalloc((size_t)(jobs ? jobs : 1), sizeof *records);
    double *all_ms = NULL;
    for (int m = 0; m < spec->n_methods; m++) {
        for (int r = 0; r < spec->runs; r++) {
            neatm_status why = {0};
            run_record rec;
            memset(&rec, 0, sizeof rec);
            /* Only complete, intact runs of this spec count. */
            int state = finished_run(spec, fingerprint, dir, m, r, &rec, &why);
            if (state < 0 && warnings) {
                neatm_fprintf(warnings, "warning: left out of the summary: ");
                neatm_status_print(&why, warnings);
            }
            if (state <= 0)
                continue;
            rec.method = m;
            records[n++] = rec;
            char *folder = run_dir(dir, spec, m, r);
            char *csv = neatm_path_join(folder, "generations.csv");
            double *ms;
            int k = read_generation_ms(csv, &ms);
            if (k > 0) {
                all_ms = neatm_xrealloc(all_ms, (size_t)(n_ms + k) * sizeof *all_ms);
                memcpy(all_ms + n_ms, ms, (size_t)k * sizeof *ms);
                n_ms += k;
            }
            free(ms);
            free(folder);
            free(csv);
        }
    }
    char *path = neatm_path_join(dir, "summary.json");
    int rc = write_summary_json(path, spec, threads, records, n, all_ms, n_ms, dir);
    int e = errno;
    if (rc)
        neatm_status_set(status, NEATM_STATUS_IO, "cannot write %s: %s", path,
                         strerror(e ? e : EIO));
    free(path);
    free(records);
    free(all_ms);
    errno = e;
    return rc;
}

int neatm_run_origin(const char *run_txt, uint64_t *seed, int *best_generation,
                     neatm_status *status)
{
    struct stat st;
    if (lstat(run_txt, &st) != 0 && errno == ENOENT)
        return 1;
    run_record rec;
    char method[64];
    if (read_run_record(run_txt, &rec, method, sizeof method, status))
        return -1;
    *seed = rec.seed;
    *best_generation = rec.best_generation;
    return 0;
}

typedef struct results_lock {
    int folder, run; /* descriptors of the lock files, -1 if not held */
} results_lock;

static int refuse_busy(const neatm_run_options *opt, const char *what, const char *holder)
{
    if (holder[0])
        neatm_status_set(opt->status, NEATM_STATUS_BUSY, "cannot run: %s is in use by another "
                         "neatm (%s); wait for it to end or use another --out", what, holder);
    else
        neatm_status_set(opt->status, NEATM_STATUS_BUSY, "cannot run: %s is in use by neatm "
                         "--only runs; a run of the whole spec needs it alone", what);
    return NEATM_STATUS_BUSY;
}

/* Two processes writing one results folder would mix their files. A run of the whole spec
 * holds DIR/.neatm-lock alone; an --only run shares it with the other --only runs and holds
 * its run folder's .neatm-lock alone, so that an array of --only jobs goes in parallel. */
static int lock_results(const neatm_run_options *opt, results_lock *lock)
{
    lock->folder = lock->run = -1;
    char holder[160];
    char *path = neatm_path_join(opt->out_dir, LOCK_NAME);
    lock->folder = neatm_lock_file(path, !opt->only_method, holder, sizeof holder);
    int status = lock->folder == -1   ? refuse_busy(opt, opt->out_dir, holder)
                 : lock->folder == -2 ? write_failed(opt, path)
                                      : NEATM_STATUS_OK;
    free(path);
    if (status != NEATM_STATUS_OK || !opt->only_method)
        return status;
    char *dir = run_dir_named(opt->out_dir, opt->only_method, opt->only_run);
    path = neatm_path_join(dir, LOCK_NAME);
    if (neatm_mkdirs(dir)) {
        status = write_failed(opt, dir);
    } else {
        lock->run = neatm_lock_file(path, 1, holder, sizeof holder);
        status = lock->run == -1   ? refuse_busy(opt, dir, holder)
                 : lock->run == -2 ? write_failed(opt, path)
                                   : NEATM_STATUS_OK;
    }
    free(dir);
    free(path);
    return status;
}

static void unlock_results(results_lock *lock)
{
    neatm_unlock_file(lock->run);
    neatm_unlock_file(lock->folder);
}

/* Every (method, run) in scope, in order. A stop request is honoured between runs too. */
static int run_jobs(const neatm_spec *spec, const neatm_run_options *opt, uint64_t fingerprint)
{
    int done = 0, status = NEATM_STATUS_OK;
    double t_start = neatm_now();
    for (int m = 0; m < spec->n_methods && status == NEATM_STATUS_OK; m++) {
        for (int r = 0; r < spec->runs && status == NEATM_STATUS_OK; r++) {
            if (!in_scope(spec, opt, m, r))
                continue;
            run_record rec;
            if (opt->resume &&
                finished_run(spec, fingerprint, opt->out_dir, m, r, &rec, NULL) == 1) {
                /* A kill between run.txt and the checkpoint's removal leaves both. */
                char *dir = run_dir(opt->out_dir, spec, m, r);
                char *checkpoint = neatm_path_join(dir, "checkpoint");
                if (!opt->mirror)
                    remove(checkpoint);
                free(dir);
                free(checkpoint);
                done++;
                continue;
            }
            if (opt->stop && *opt->stop) {
                status = NEATM_STATUS_INTERRUPTED;
                break;
            }
            status = run_one(spec, opt, m, r, done, t_start, fingerprint, &rec);
            if (status == NEATM_STATUS_OK)
                done++;
        }
    }
    return status;
}

int neatm_experiment_run(const neatm_spec *spec, const neatm_run_options *opt)
{
    int threads = neatm_spec_threads(spec);
    uint64_t fingerprint = neatm_spec_fingerprint(spec);
    if (opt->mirror) /* the same runs as the writer (which checks the folder), nothing written */
        return run_jobs(spec, opt, fingerprint);
    if (neatm_mkdirs(opt->out_dir))
        return write_failed(opt, opt->out_dir);
    results_lock lock;
    int status = lock_results(opt, &lock);
    if (status == NEATM_STATUS_OK && !opt->resume)
        status = claim_results_folder(opt);
    if (status == NEATM_STATUS_OK && opt->resume)
        status = check_resumable(spec, opt);
    if (status == NEATM_STATUS_OK && opt->resume)
        status = check_run_folders(spec, opt, fingerprint);
    char *resolved = neatm_path_join(opt->out_dir, "spec.resolved.yaml");
    if (status == NEATM_STATUS_OK && write_resolved_spec(resolved, spec, threads))
        status = write_failed(opt, resolved);
    free(resolved);
    if (status == NEATM_STATUS_OK)
        status = run_jobs(spec, opt, fingerprint);
    /* An --only run leaves summary.json to `neatm summarize`: parallel jobs never race on it. */
    if ((status == NEATM_STATUS_OK || status == NEATM_STATUS_INTERRUPTED) && !opt->only_method) {
        char *summary = neatm_path_join(opt->out_dir, "summary.json");
        if (neatm_experiment_summarize(spec, opt->out_dir, threads, NULL, NULL))
            status = write_failed(opt, summary);
        free(summary);
    }
    unlock_results(&lock);
    if (status == NEATM_STATUS_INTERRUPTED)
        neatm_status_set(opt->status, status, "interrupted: the finished runs and the "
                         "checkpoints are written; --resume goes on");
    return status;
}
