/* Checkpoints: a run's whole state after a finished generation, so that it can go on exactly
 * as if it had never stopped. Text with a version line and an FNV-1a checksum at the end; a
 * truncated, corrupted or foreign file is refused with a reason, never half-read. */
#include "neat_internal.h"
#include "run_results.h"
#include "util.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* Version 3 added the species rows (species.csv); a version 2 checkpoint still resumes, its
 * run then writing no species.csv (its earlier generations' species are not known). */
#define CHECKPOINT_MAGIC "neatm-checkpoint 3"
#define CHECKPOINT_MAGIC_2 "neatm-checkpoint 2"
#define MAX_CHECKPOINT_BYTES ((size_t)1 << 30)

static void write_row(FILE *out, const run_columns *cols, const generation_row *r)
{
    neatm_fprintf(out, "%d %a %a %a %a %d %d %a %a ", r->generation, r->best_fitness,
                  r->mean_fitness,
                  r->median_fitness, r->best_score, r->species, r->best_hidden, r->mean_hidden,
                  r->mean_connections);
    for (int c = 0; c < cols->n; c++) {
        if (cols->column[c].integer)
            neatm_fprintf(out, "%d ", (int)r->extra[c]);
        else
            neatm_fprintf(out, "%a ", r->extra[c]);
    }
    neatm_fprintf(out, "%lld %d %a %a\n", r->evaluations, r->solved, r->generation_seconds,
                  r->wall_seconds);
}

static int read_row(FILE *in, const run_columns *cols, generation_row *r)
{
    if (fscanf(in, " %d %la %la %la %la %d %d %la %la", &r->generation, &r->best_fitness,
               &r->mean_fitness, &r->median_fitness, &r->best_score, &r->species,
               &r->best_hidden, &r->mean_hidden, &r->mean_connections) != 9)
        return -1;
    for (int c = 0; c < cols->n; c++) {
        int v;
        if (cols->column[c].integer ? fscanf(in, " %d", &v) != 1
                                    : fscanf(in, " %la", &r->extra[c]) != 1)
            return -1;
        if (cols->column[c].integer)
            r->extra[c] = v;
    }
    return fscanf(in, " %lld %d %la %la", &r->evaluations, &r->solved, &r->generation_seconds,
                  &r->wall_seconds) == 4
               ? 0
               : -1;
}

/* A heterogeneous team's state after the run's population: the other roles' populations,
 * the collaborators and the champion's team. */
static void write_roles(FILE *out, const run_state *st)
{
    neatm_fprintf(out, "roles %d\n", st->n_roles);
    for (int k = 1; k < st->n_roles; k++)
        neat_population_write(st->role_pop[k], out);
    for (int k = 0; k < st->n_roles; k++)
        neatm_genome_write(st->collaborator[k], out);
    for (int k = 0; st->has_champion && k < st->n_roles; k++)
        neatm_genome_write(st->team[k], out);
}

/* A genome of this run's shape, read into into; -1 with why in err. */
static int read_fitting_genome(FILE *in, const neatm_neat_def *def, neatm_genome *into,
                               neatm_status *status)
{
    if (fscanf(in, " ") < 0) /* the genome reader starts at its first line */
        return neatm_error(status, "missing");
    neatm_genome *g = neatm_genome_read(in, status);
    if (g && neat_genome_fits(def, g, status)) {
        neatm_genome_destroy(g);
        g = NULL;
    }
    if (!g) {
        neatm_status_fold_place(status); /* the genome's lines count from its own start */
        return -1;
    }
    neatm_genome_copy(into, g);
    neatm_genome_destroy(g);
    return 0;
}

/* What write_roles wrote, into st (its team and collaborator genomes allocated already). */
static int read_roles(FILE *in, const neatm_neat_def *def, int rows, run_state *st,
                      neatm_status *status)
{
    int n = 0;
    if (fscanf(in, " roles %d", &n) != 1 || n != st->n_roles)
        return neatm_error(status, "not a team of %d roles", st->n_roles);
    for (int k = 1; k < n; k++) {
        st->role_pop[k] = neat_population_read(def, in, status);
        if (!st->role_pop[k]) {
            neatm_status_prefix(status, "role %d: ", k);
            return -1;
        }
        if (st->role_pop[k]->generation != rows)
            return neatm_error(status, "role %d: its population is not at the "
                               "generation after its rows", k);
    }
    for (int k = 0; k < n; k++)
        if (read_fitting_genome(in, def, st->collaborator[k], status)) {
            neatm_status_prefix(status, "collaborator of role %d: ", k);
            return -1;
        }
    for (int k = 0; st->has_champion && k < n; k++)
        if (read_fitting_genome(in, def, st->team[k], status)) {
            neatm_status_prefix(status, "champion team, role %d: ", k);
            return -1;
        }
    return 0;
}

int checkpoint_save(const char *path, const char *method, const run_columns *cols,
                    const run_state *st, const run_record *rec, long long evaluations,
                    const neatm_population *pop)
{
    char *body = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&body, &len);
    if (!mem)
        return -1;
    neatm_fprintf(mem, "%s\nrun %s %d %llu\nspec %016llx\nevaluations %lld\n", CHECKPOINT_MAGIC,
                  method, rec->run, (unsigned long long)rec->seed,
                  (unsigned long long)rec->spec_fingerprint, evaluations);
    neatm_fprintf(mem, "record %d %lld %d %d %a %d %a %a\n", rec->solved, rec->evaluations,
                  rec->solve_generation, rec->solution_hidden, rec->best_fitness,
                  rec->best_generation, rec->best_score, rec->final_mean_fitness);
    neatm_fprintf(mem, "rows %d\n", st->n_rows);
    for (int i = 0; i < st->n_rows; i++)
        write_row(mem, cols, &st->rows[i]);
    neatm_fprintf(mem, "species-rows %d\n", st->n_species);
    for (int i = 0; i < st->n_species; i++) {
        const neatm_species_stats *sp = &st->species[i];
        neatm_fprintf(mem, "%d %d %d %d %a %a %a\n", st->species_generation[i], sp->role, sp->id,
                      sp->size, sp->min_fitness, sp->mean_fitness, sp->max_fitness);
    }
    neatm_fprintf(mem, "run-champion %d\n", st->has_champion);
    if (st->has_champion)
        neatm_genome_write(st->champion, mem);
    neat_population_write(pop, mem);
    if (st->n_roles > 1)
        write_roles(mem, st);
    int failed = ferror(mem) != 0;
    failed |= fclose(mem) != 0;
    int rc = failed ? -1 : neatm_write_checksummed(path, body, len);
    int e = errno;
    free(body);
    errno = e;
    return rc;
}

/* Every generation evaluates the whole population, and the record points into the rows: a
 * checkpoint whose counts say otherwise was not written by a run (and would overflow them). */
static int counts_fit(const neatm_neat_def *def, int rows, int roles, long long evaluations,
                      const run_record *rec)
{
    int last = rows > 0 ? rows - 1 : 0;
    long long all = (long long)rows * def->population * roles;
    /* Elites that keep their evaluation are not counted again; the first generation is
     * evaluated whole. */
    int counted = def->reevaluate_elites
                      ? evaluations == all
                      : evaluations <= all && evaluations >= (rows > 0 ? def->population : 0);
    return counted && rec->evaluations >= 0 &&
           rec->evaluations <= evaluations && (rec->solved == 0 || rec->solved == 1) &&
           rec->solve_generation >= -1 && rec->solve_generation <= last &&
           rec->best_generation >= 0 && rec->best_generation <= last &&
           rec->solution_hidden >= 0;
}

int checkpoint_load(const char *path, const neatm_neat_def *def, const run_columns *cols,
                    int capacity, run_state *st, run_record *rec, long long *evaluations,
                    neatm_population **pop, neatm_status *status)
{
    size_t len;
    int version = 3;
    char *data = neatm_read_checksummed(path, CHECKPOINT_MAGIC, "checkpoint",
                                        MAX_CHECKPOINT_BYTES, &len, status);
    if (!data && (data = neatm_read_checksummed(path, CHECKPOINT_MAGIC_2, "checkpoint",
                                                MAX_CHECKPOINT_BYTES, &len, NULL)))
        version = 2;
    if (!data)
        return -1;
    FILE *in = fmemopen(data, len, "r");
    char method[64];
    unsigned long long seed, fingerprint;
    int rows = -1, has_champion = -1, run, species_rows = 0;
    int ok = fscanf(in, "%*[^\n] run %63s %d %llu spec %16llx evaluations %lld", method, &run,
                    &seed, &fingerprint, evaluations) == 5 &&
             fscanf(in, " record %d %lld %d %d %la %d %la %la", &rec->solved, &rec->evaluations,
                    &rec->solve_generation, &rec->solution_hidden, &rec->best_fitness,
                    &rec->best_generation, &rec->best_score, &rec->final_mean_fitness) == 8 &&
             fscanf(in, " rows %d", &rows) == 1 && rows >= 0 && rows <= capacity;
    if (!ok) {
        neatm_error(status, "malformed header (or more generations than the spec has)");
        goto bad;
    }
    if (seed != rec->seed || run != rec->run) {
        neatm_error(status, "belongs to another run (seed or run number differ)");
        goto bad;
    }
    if (fingerprint != rec->spec_fingerprint) {
        neatm_error(status, "made by another spec (fingerprint %016llx, this spec's is "
                    "%016llx)", fingerprint, (unsigned long long)rec->spec_fingerprint);
        goto bad;
    }
    int roles = st->n_roles > 1 ? st->n_roles : 1;
    if (!counts_fit(def, rows, roles, *evaluations, rec)) {
        neatm_error(status, "its evaluations or record do not fit its %d generations", rows);
        goto bad;
    }
    for (st->n_rows = 0; st->n_rows < rows; st->n_rows++) {
        generation_row *row = run_state_reserve_row(st);
        if (read_row(in, cols, row)) {
            neatm_error(status, "generation row %d is malformed", st->n_rows);
            goto bad;
        }
        st->generation_ms[st->n_rows] = 1000.0 * row->generation_seconds;
    }
    rec->generations = rows;
    st->species_unknown = version == 2;
    if (version >= 3 && (fscanf(in, " species-rows %d", &species_rows) != 1 || species_rows < 0 ||
                         species_rows > (long long)rows * def->population * roles)) {
        neatm_error(status, "malformed species rows");
        goto bad;
    }
    for (int i = 0; i < species_rows; i++) {
        int gen, role, id, size;
        double lo, mean, hi;
        int prev = i ? st->species_generation[i - 1] : 0;
        if (fscanf(in, " %d %d %d %d %la %la %la", &gen, &role, &id, &size, &lo, &mean, &hi) != 7 ||
            gen < prev || gen >= rows || role < 0 || role >= roles || id < 0 || size < 1 ||
            size > def->population) {
            neatm_error(status, "species row %d is malformed", i);
            goto bad;
        }
        run_state_add_species_row(st, gen, (neatm_species_stats){role, id, size, lo, mean, hi});
    }
    if (fscanf(in, " run-champion %d ", &has_champion) != 1 || has_champion < 0 ||
        has_champion > 1) {
        neatm_error(status, "malformed run champion");
        goto bad;
    }
    st->has_champion = has_champion;
    if (has_champion) {
        neatm_genome *c = neatm_genome_read(in, status);
        if (c && neat_genome_fits(def, c, status)) {
            neatm_genome_destroy(c);
            c = NULL;
        }
        if (!c) {
            neatm_status_fold_place(status); /* the genome's lines count from its own start */
            neatm_status_prefix(status, "run champion: ");
            goto bad;
        }
        neatm_genome_copy(st->champion, c);
        neatm_genome_destroy(c);
    }
    *pop = neat_population_read(def, in, status);
    if (!*pop)
        goto bad;
    if ((*pop)->generation != rows) {
        neatm_error(status, "its population is not at the generation after its rows");
        neatm_population_destroy(*pop);
        *pop = NULL;
        goto bad;
    }
    if (st->n_roles > 1 && read_roles(in, def, rows, st, status)) {
        neatm_population_destroy(*pop);
        *pop = NULL;
        goto bad;
    }
    fclose(in);
    free(data);
    return 0;
bad:
    neatm_status_in_file(status, path);
    fclose(in);
    free(data);
    return -1;
}
