#include "run_results.h"
#include "commit.h"
#include "morph.h"
#include "neatm/neatm.h"
#include "util.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double median_of(double *values, int n)
{
    if (n <= 0)
        return NAN;
    qsort(values, (size_t)n, sizeof *values, compare_doubles);
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

generation_row *run_state_reserve_row(run_state *st)
{
    if (st->n_rows == st->cap_rows) {
        st->cap_rows = st->cap_rows ? 2 * st->cap_rows : 64;
        st->rows = neatm_xrealloc(st->rows, (size_t)st->cap_rows * sizeof *st->rows);
        st->generation_ms = neatm_xrealloc(st->generation_ms,
                                           (size_t)st->cap_rows * sizeof *st->generation_ms);
    }
    return &st->rows[st->n_rows];
}

void run_state_add_species_row(run_state *st, int gen, neatm_species_stats stats)
{
    if (st->n_species == st->cap_species) {
        st->cap_species = st->cap_species ? 2 * st->cap_species : 64;
        st->species = neatm_xrealloc(st->species, (size_t)st->cap_species * sizeof *st->species);
        st->species_generation = neatm_xrealloc(
            st->species_generation, (size_t)st->cap_species * sizeof *st->species_generation);
    }
    st->species_generation[st->n_species] = gen;
    st->species[st->n_species++] = stats;
}

void run_state_add_species(run_state *st, const neatm_population *pop, int role, int gen)
{
    int first = st->n_species, n = neatm_population_species_count(pop);
    for (int s = 0; s < n; s++)
        run_state_add_species_row(st, gen, (neatm_species_stats){
            role, neatm_population_species_id(pop, s), 0, INFINITY, 0.0, -INFINITY});
    /* Members in index order: the same sums, so the same doubles, on every machine. */
    neatm_species_stats *rows = st->species + first;
    for (int i = 0; i < neatm_population_size(pop); i++) {
        neatm_species_stats *sp = &rows[neatm_population_species_of(pop, i)];
        double f = neatm_population_genome(pop, i)->fitness;
        sp->size++;
        sp->mean_fitness += f;
        sp->min_fitness = fmin(sp->min_fitness, f);
        sp->max_fitness = fmax(sp->max_fitness, f);
    }
    for (int s = 0; s < n; s++)
        rows[s].mean_fitness /= rows[s].size;
}

run_columns run_columns_of(const neatm_task *task, const neatm_neat_def *def)
{
    run_columns c;
    memset(&c, 0, sizeof c);
    c.n_body_types = morph_column_types(&def->morph, c.body_types);
    for (int k = 0; k < 4 * c.n_body_types; k++, c.n++)
        morph_column(c.body_types, k, c.column[c.n].name, sizeof c.column[c.n].name,
                     &c.column[c.n].integer);
    c.n_body = c.n;
    for (int i = 0; i < task->n_columns; i++, c.n++) {
        snprintf(c.column[c.n].name, sizeof c.column[c.n].name, "%s", task->columns[i].name);
        c.column[c.n].integer = task->columns[i].integer;
    }
    return c;
}

void run_columns_add_roles(run_columns *cols, int n_roles)
{
    cols->first_role_column = cols->n;
    cols->n_listed_roles = n_roles > 1 ? n_roles : 0;
    for (int k = 0; k < cols->n_listed_roles; k++) {
        snprintf(cols->column[cols->n].name, sizeof cols->column[cols->n].name,
                 "role%d_best_fitness", k);
        cols->column[cols->n++].integer = 0;
        snprintf(cols->column[cols->n].name, sizeof cols->column[cols->n].name,
                 "role%d_best_sensors", k);
        cols->column[cols->n++].integer = 1;
    }
}

void run_columns_fill(const run_columns *cols, const neatm_task *task, const void *params,
                      const neatm_population *pop, generation_row *row)
{
    morph_generation_values(pop, cols->body_types, cols->n_body_types, row->extra);
    if (task->n_columns > 0)
        task->generation_values(params, pop, row->extra + cols->n_body);
}

#define MAX_RUN_FILE_BYTES ((size_t)1 << 30)
#define RUN_MAGIC "neatm-run 2"

/* Text built in memory, so that its checksum is that of exactly the bytes written. */
static int write_with_checksum(const char *path, char *text, size_t len, uint64_t *checksum)
{
    *checksum = neatm_fnv1a(NEATM_FNV_OFFSET, text, len);
    int rc = neatm_atomic_write(path, text, len);
    int e = errno;
    free(text);
    errno = e;
    return rc;
}

int write_generations_csv(const char *path, const run_columns *cols,
                          const generation_row *rows, int n, uint64_t *checksum)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out)
        return -1;
    neatm_fprintf(out, "generation,best_fitness,mean_fitness,median_fitness,best_score,species,"
                       "best_hidden_nodes,mean_hidden_nodes,mean_connections,");
    for (int c = 0; c < cols->n; c++)
        neatm_fprintf(out, "%s,", cols->column[c].name);
    neatm_fprintf(out, "evaluations,solved,generation_seconds,wall_seconds\n");
    for (int i = 0; i < n; i++) {
        const generation_row *r = &rows[i];
        neatm_fprintf(out, "%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,", r->generation,
                      r->best_fitness, r->mean_fitness, r->median_fitness, r->best_score,
                      r->species,
                      r->best_hidden, r->mean_hidden, r->mean_connections);
        for (int c = 0; c < cols->n; c++) {
            if (cols->column[c].integer)
                neatm_fprintf(out, "%d,", (int)r->extra[c]);
            else
                neatm_fprintf(out, "%.17g,", r->extra[c]);
        }
        neatm_fprintf(out, "%lld,%d,%.6f,%.6f\n", r->evaluations, r->solved, r->generation_seconds,
                      r->wall_seconds);
    }
    if (fclose(out) != 0) {
        free(text);
        return -1;
    }
    return write_with_checksum(path, text, len, checksum);
}

int write_species_csv(const char *path, const run_state *st)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out)
        return -1;
    neatm_fprintf(out, "generation,role,species,size,min_fitness,mean_fitness,max_fitness\n");
    for (int i = 0; i < st->n_species; i++) {
        const neatm_species_stats *s = &st->species[i];
        neatm_fprintf(out, "%d,%d,%d,%d,%.17g,%.17g,%.17g\n", st->species_generation[i], s->role,
                      s->id,
                      s->size, s->min_fitness, s->mean_fitness, s->max_fitness);
    }
    if (fclose(out) != 0) {
        free(text);
        return -1;
    }
    uint64_t checksum;
    return write_with_checksum(path, text, len, &checksum);
}

int save_champion_team(const char *path, neatm_genome *const *team, int n, uint64_t *checksum)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out)
        return -1;
    int failed = 0;
    for (int k = 0; k < n; k++)
        failed |= neatm_genome_write(team[k], out) != 0;
    failed |= fclose(out) != 0;
    if (failed) {
        free(text);
        return -1;
    }
    return write_with_checksum(path, text, len, checksum);
}

int write_run_record(const char *path, run_record *r, const char *method)
{
    snprintf(r->commit, sizeof r->commit, "%s", NEATM_COMMIT); /* this build finished it */
    char *body = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&body, &len);
    if (!out)
        return -1;
    char champion[24] = "none";
    if (r->has_champion)
        snprintf(champion, sizeof champion, "%016llx", (unsigned long long)r->champion_checksum);
    neatm_fprintf(out, RUN_MAGIC "\nmethod %s\nrun %d\nseed %llu\nspec %016llx\ngenerations %d\n"
                       "solved %d\nevaluations %lld\nsolve_generation %d\nsolution_hidden %d\n"
                       "best_fitness %a\nbest_generation %d\nbest_score %a\n"
                       "final_mean_fitness %a\nms_per_generation %a\n"
                       "generations.csv %016llx\nchampion.genome %s\ncommit %s\nend\n",
                  method, r->run, (unsigned long long)r->seed,
                  (unsigned long long)r->spec_fingerprint,
                  r->generations, r->solved, r->evaluations, r->solve_generation,
                  r->solution_hidden,
                  r->best_fitness, r->best_generation, r->best_score, r->final_mean_fitness,
                  r->ms_per_generation, (unsigned long long)r->csv_checksum, champion, r->commit);
    if (fclose(out) != 0) {
        free(body);
        return -1;
    }
    int rc = neatm_write_checksummed(path, body, len);
    int e = errno;
    free(body);
    errno = e;
    return rc;
}

int read_run_record(const char *path, run_record *r, char *method, size_t method_size,
                    neatm_status *status)
{
    size_t len;
    char *body = neatm_read_checksummed(path, RUN_MAGIC, "run record", MAX_RUN_FILE_BYTES, &len,
                                        status);
    if (!body)
        return -1;
    char name[64] = "", champion[24] = "";
    unsigned long long seed = 0, fingerprint = 0, csv = 0;
    int end = -1;
    int ok = sscanf(body, RUN_MAGIC " method %63s run %d seed %llu spec %16llx generations %d "
                          "solved %d evaluations %lld solve_generation %d solution_hidden %d "
                          "best_fitness %la best_generation %d best_score %la "
                          "final_mean_fitness %la ms_per_generation %la generations.csv %16llx "
                          "champion.genome %20s%n",
                    name, &r->run, &seed, &fingerprint, &r->generations, &r->solved,
                    &r->evaluations, &r->solve_generation, &r->solution_hidden,
                    &r->best_fitness, &r->best_generation, &r->best_score,
                    &r->final_mean_fitness, &r->ms_per_generation, &csv, champion, &end);
    /* Then the commit that finished the run, which run.txt files written before it was
     * recorded lack, and "end". */
    r->commit[0] = '\0';
    if (ok == 16 && end >= 0) {
        int at = end, tail = -1;
        end = -1;
        if (sscanf(body + at, " commit %47s%n", r->commit, &tail) == 1)
            at += tail;
        else
            r->commit[0] = '\0';
        tail = -1;
        sscanf(body + at, " end%n", &tail);
        end = tail >= 0 ? at + tail : -1;
    }
    char *hex_end = NULL;
    unsigned long long champion_sum = strtoull(champion, &hex_end, 16);
    int champion_ok = !strcmp(champion, "none") || (strlen(champion) == 16 && !*hex_end);
    free(body);
    if (ok != 16 || end < 0 || !champion_ok) {
        neatm_error(status, "not a complete neatm run record (field %d)", ok < 16 ? ok + 1 : 16);
        neatm_status_in_file(status, path);
        return -1;
    }
    r->seed = seed;
    r->spec_fingerprint = fingerprint;
    r->csv_checksum = csv;
    r->has_champion = strcmp(champion, "none") != 0;
    r->champion_checksum = r->has_champion ? champion_sum : 0;
    snprintf(method, method_size, "%s", name);
    return 0;
}

/* leaf in dir must exist (or not, if !expected) with this checksum. */
static int verify_file(const char *dir, const char *leaf, int expected, uint64_t checksum,
                       neatm_status *status)
{
    char *path = neatm_path_join(dir, leaf);
    size_t len;
    char *data = expected ? neatm_read_regular(path, MAX_RUN_FILE_BYTES, &len, status) : NULL;
    int rc = 0;
    if (expected && !data) {
        rc = -1;
    } else if (data && neatm_fnv1a(NEATM_FNV_OFFSET, data, len) != checksum) {
        rc = neatm_error(status, "corrupted (its checksum is not the one run.txt records)");
    }
    if (rc)
        neatm_status_in_file(status, path);
    free(data);
    free(path);
    return rc;
}

int verify_run_files(const char *dir, const run_record *rec, neatm_status *status)
{
    if (verify_file(dir, "generations.csv", 1, rec->csv_checksum, status))
        return -1;
    return verify_file(dir, "champion.genome", rec->has_champion, rec->champion_checksum, status);
}

int read_generation_ms(const char *path, double **ms)
{
    *ms = NULL;
    FILE *in = neatm_fopen_regular(path, NULL);
    if (!in)
        return -1;
    char line[4096];
    int n = 0, cap = 0, column = -1;
    if (fgets(line, sizeof line, in)) { /* find the column by its name */
        int k = 0;
        for (char *tok = strtok(line, ",\n"); tok; tok = strtok(NULL, ",\n"), k++)
            if (strcmp(tok, "generation_seconds") == 0)
                column = k;
    }
    while (column >= 0 && fgets(line, sizeof line, in)) {
        char *p = line;
        for (int k = 0; k < column && p; k++) {
            p = strchr(p, ',');
            p = p ? p + 1 : NULL;
        }
        if (!p)
            break;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            *ms = neatm_xrealloc(*ms, (size_t)cap * sizeof **ms);
        }
        (*ms)[n++] = 1000.0 * strtod(p, NULL);
    }
    fclose(in);
    return column >= 0 ? n : -1;
}

static void json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            neatm_fprintf(out, "\\%c", c);
        else if (c < 0x20)
            neatm_fprintf(out, "\\u%04x", c);
        else
            fputc(c, out);
    }
    fputc('"', out);
}

static void json_number(FILE *out, double v)
{
    if (isfinite(v))
        neatm_fprintf(out, "%.17g", v);
    else
        neatm_fprintf(out, "null");
}

/* Aggregates over the records of one method, or of all (method < 0). */
static void write_aggregates(FILE *out, const run_record *records, int n, int method,
                             double ms_per_generation, const char *indent)
{
    int runs = 0, solved = 0;
    double sum_evals = 0, sum_gens = 0, sum_hidden = 0, sum_best = 0, sum_final = 0;
    double sum_score = 0, max_best = -INFINITY, max_score = -INFINITY;
    double *evals = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *evals);
    for (int i = 0; i < n; i++) {
        const run_record *r = &records[i];
        if (method >= 0 && r->method != method)
            continue;
        runs++;
        sum_best += r->best_fitness;
        sum_final += r->final_mean_fitness;
        sum_score += r->best_score;
        max_best = r->best_fitness > max_best ? r->best_fitness : max_best;
        max_score = r->best_score > max_score ? r->best_score : max_score;
        if (!r->solved)
            continue;
        evals[solved++] = (double)r->evaluations;
        sum_evals += (double)r->evaluations;
        sum_gens += r->solve_generation + 1;
        sum_hidden += r->solution_hidden;
    }
    double s = solved ? (double)solved : NAN;
    neatm_fprintf(out, "%s\"runs\": %d,\n%s\"solved_runs\": %d,\n", indent, runs, indent, solved);
    neatm_fprintf(out, "%s\"mean_evaluations\": ", indent);
    json_number(out, sum_evals / s);
    neatm_fprintf(out, ",\n%s\"median_evaluations\": ", indent);
    json_number(out, median_of(evals, solved));
    neatm_fprintf(out, ",\n%s\"mean_generations\": ", indent);
    json_number(out, sum_gens / s);
    neatm_fprintf(out, ",\n%s\"mean_hidden_nodes\": ", indent);
    json_number(out, sum_hidden / s);
    neatm_fprintf(out, ",\n%s\"mean_best_fitness\": ", indent);
    json_number(out, runs ? sum_best / runs : NAN);
    neatm_fprintf(out, ",\n%s\"max_best_fitness\": ", indent);
    json_number(out, runs ? max_best : NAN);
    neatm_fprintf(out, ",\n%s\"mean_final_mean_fitness\": ", indent);
    json_number(out, runs ? sum_final / runs : NAN);
    neatm_fprintf(out, ",\n%s\"mean_best_task_performance\": ", indent);
    json_number(out, runs ? sum_score / runs : NAN);
    neatm_fprintf(out, ",\n%s\"max_best_task_performance\": ", indent);
    json_number(out, runs ? max_score : NAN);
    neatm_fprintf(out, ",\n%s\"ms_per_generation\": ", indent);
    json_number(out, ms_per_generation);
    free(evals);
}

static void write_genome_words(FILE *out, const neatm_genome *g)
{
    neatm_fprintf(out, "{\"hidden_nodes\": %d, \"connections\": %d",
                  neatm_genome_count_nodes(g, NEATM_NODE_HIDDEN), neatm_genome_count_enabled(g));
    morph_champion_json(g, out);
    neatm_fprintf(out, "}");
}

/* The run's champion.genome, in words: network size and body; a team's (team.roles above 1)
 * role 0 as the champion and every role in "team". */
static void write_champion(FILE *out, const char *run_root, const neatm_spec *spec,
                           const run_record *r)
{
    char leaf[96];
    snprintf(leaf, sizeof leaf, "%s/run-%02d/champion.genome",
             neatm_method_name(spec->methods[r->method]), r->run);
    char *path = neatm_path_join(run_root, leaf);
    neatm_genome *team[NEATM_MAX_BODIES];
    int n = neatm_team_load(path, team, NEATM_MAX_BODIES, NULL);
    free(path);
    if (n < 1)
        return;
    neatm_fprintf(out, ", \"champion\": ");
    write_genome_words(out, team[0]);
    for (int k = 0; n > 1 && k < n; k++) {
        neatm_fprintf(out, "%s", k ? ", " : ", \"team\": [");
        write_genome_words(out, team[k]);
    }
    neatm_fprintf(out, "%s", n > 1 ? "]" : "");
    for (int k = 0; k < n; k++)
        neatm_genome_destroy(team[k]);
}

int write_summary_json(const char *path, const neatm_spec *spec, int threads,
                       const run_record *records, int n, const double *generation_ms,
                       int n_generation_ms, const char *run_root)
{
    neatm_atomic_file af;
    if (neatm_atomic_open(&af, path))
        return -1;
    FILE *out = af.fp;
    double *ms = neatm_xmalloc((size_t)(n_generation_ms ? n_generation_ms : 1) * sizeof *ms);
    if (n_generation_ms)
        memcpy(ms, generation_ms, (size_t)n_generation_ms * sizeof *ms);
    double median_ms = median_of(ms, n_generation_ms);
    free(ms);

    neatm_fprintf(out, "{\n  \"spec\": ");
    json_string(out, spec->name);
    /* commit: the neatm that wrote this summary; each record names the one that finished
     * its run. Every run of a folder is of the spec (the runner checks). */
    neatm_fprintf(out, ",\n  \"task\": \"%s\",\n  \"version\": \"%s\",\n  \"commit\": ",
                  spec->task->name, NEATM_VERSION);
    json_string(out, NEATM_COMMIT);
    neatm_fprintf(out, ",\n  \"spec_fingerprint\": \"%016llx\",\n",
                  (unsigned long long)neatm_spec_fingerprint(spec));
    /* Seeds also as strings: jq and JavaScript round numbers past 2^53. */
    neatm_fprintf(out, "  \"seed\": %llu,\n  \"seed_string\": \"%llu\",\n  \"threads\": %d,\n",
                  (unsigned long long)spec->seed, (unsigned long long)spec->seed, threads);
    neatm_fprintf(out, "  \"population\": %d,\n", spec->neat.population);
    if (spec->task->summary_fields)
        spec->task->summary_fields(neatm_spec_params_const(spec), spec, out);
    write_aggregates(out, records, n, -1, median_ms, "  ");
    neatm_fprintf(out, ",\n  \"methods\": {\n");
    for (int m = 0; m < spec->n_methods; m++) {
        double *mine = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *mine);
        int k = 0;
        for (int i = 0; i < n; i++)
            if (records[i].method == m)
                mine[k++] = records[i].ms_per_generation;
        neatm_fprintf(out, "    \"%s\": {\n", neatm_method_name(spec->methods[m]));
        write_aggregates(out, records, n, m, median_of(mine, k), "      ");
        neatm_fprintf(out, "\n    }%s\n", m + 1 < spec->n_methods ? "," : "");
        free(mine);
    }
    neatm_fprintf(out, "  },\n  \"records\": [\n");
    for (int i = 0; i < n; i++) {
        const run_record *r = &records[i];
        neatm_fprintf(out, "    {\"method\": \"%s\", \"run\": %d, \"seed\": %llu, "
                           "\"seed_string\": \"%llu\", \"generations\": %d, "
                           "\"solved\": %s, \"evaluations\": %lld, \"solve_generation\": %d, "
                           "\"solution_hidden_nodes\": %d, \"best_fitness\": ",
                      neatm_method_name(spec->methods[r->method]), r->run,
                      (unsigned long long)r->seed, (unsigned long long)r->seed, r->generations,
                      r->solved ? "true" : "false",
                      r->evaluations, r->solve_generation, r->solution_hidden);
        json_number(out, r->best_fitness);
        neatm_fprintf(out, ", \"best_generation\": %d, \"best_task_performance\": ",
                      r->best_generation);
        json_number(out, r->best_score);
        neatm_fprintf(out, ", \"final_mean_fitness\": ");
        json_number(out, r->final_mean_fitness);
        neatm_fprintf(out, ", \"ms_per_generation\": ");
        json_number(out, r->ms_per_generation);
        if (r->commit[0]) {
            neatm_fprintf(out, ", \"commit\": ");
            json_string(out, r->commit);
        }
        write_champion(out, run_root, spec, r);
        neatm_fprintf(out, "}%s\n", i + 1 < n ? "," : "");
    }
    neatm_fprintf(out, "  ]\n}\n");
    return neatm_atomic_commit(&af);
}
