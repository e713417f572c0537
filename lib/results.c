#include "results.h"
#include "neatm/neatm.h"
#include "util.h"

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

int write_generations_csv(const char *path, const generation_row *rows, int n)
{
    neatm_atomic_file af;
    if (neatm_atomic_open(&af, path))
        return -1;
    fprintf(af.fp, "generation,best_fitness,mean_fitness,median_fitness,best_score,species,"
                   "best_hidden_nodes,mean_hidden_nodes,mean_connections,best_ir_sensors,"
                   "best_ultrasonic_sensors,mean_ir_sensors,mean_ultrasonic_sensors,"
                   "evaluations,solved,generation_seconds,wall_seconds\n");
    for (int i = 0; i < n; i++) {
        const generation_row *r = &rows[i];
        fprintf(af.fp, "%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%d,%d,%.17g,%.17g,%lld,%d,"
                       "%.6f,%.6f\n",
                r->generation, r->best_fitness, r->mean_fitness, r->median_fitness,
                r->best_score, r->species, r->best_hidden, r->mean_hidden, r->mean_connections,
                r->best_sensors[0], r->best_sensors[1], r->mean_sensors[0], r->mean_sensors[1],
                r->evaluations, r->solved, r->generation_seconds, r->wall_seconds);
    }
    return neatm_atomic_commit(&af);
}

static void json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c < 0x20)
            fprintf(out, "\\u%04x", c);
        else
            fputc(c, out);
    }
    fputc('"', out);
}

static void json_number(FILE *out, double v)
{
    if (isfinite(v))
        fprintf(out, "%.17g", v);
    else
        fprintf(out, "null");
}

/* Aggregates over the records of one method, or of all (method < 0). */
static void write_aggregates(FILE *out, const run_record *records, int n, int method,
                             double ms_per_generation, const char *indent)
{
    int runs = 0, solved = 0;
    double sum_evals = 0, sum_gens = 0, sum_hidden = 0, sum_best = 0;
    double *evals = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *evals);
    for (int i = 0; i < n; i++) {
        const run_record *r = &records[i];
        if (method >= 0 && r->method != method)
            continue;
        runs++;
        sum_best += r->best_fitness;
        if (!r->solved)
            continue;
        evals[solved++] = (double)r->evaluations;
        sum_evals += (double)r->evaluations;
        sum_gens += r->solve_generation + 1;
        sum_hidden += r->solution_hidden;
    }
    double s = solved ? (double)solved : NAN;
    fprintf(out, "%s\"runs\": %d,\n%s\"solved_runs\": %d,\n", indent, runs, indent, solved);
    fprintf(out, "%s\"mean_evaluations\": ", indent);
    json_number(out, sum_evals / s);
    fprintf(out, ",\n%s\"median_evaluations\": ", indent);
    json_number(out, median_of(evals, solved));
    fprintf(out, ",\n%s\"mean_generations\": ", indent);
    json_number(out, sum_gens / s);
    fprintf(out, ",\n%s\"mean_hidden_nodes\": ", indent);
    json_number(out, sum_hidden / s);
    fprintf(out, ",\n%s\"mean_best_fitness\": ", indent);
    json_number(out, runs ? sum_best / runs : NAN);
    fprintf(out, ",\n%s\"ms_per_generation\": ", indent);
    json_number(out, ms_per_generation);
    free(evals);
}

int write_summary_json(const char *path, const neatm_spec *spec, int threads,
                       const run_record *records, int n, const double *generation_ms,
                       int n_generation_ms)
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

    fprintf(out, "{\n  \"spec\": ");
    json_string(out, spec->name);
    fprintf(out, ",\n  \"task\": \"%s\",\n  \"version\": \"%s\",\n", neatm_task_name(spec->task),
            NEATM_VERSION);
    fprintf(out, "  \"seed\": %llu,\n  \"threads\": %d,\n", (unsigned long long)spec->seed,
            threads);
    fprintf(out, "  \"population\": %d,\n", spec->neat.population);
    write_aggregates(out, records, n, -1, median_ms, "  ");
    fprintf(out, ",\n  \"methods\": {\n");
    for (int m = 0; m < spec->n_methods; m++) {
        double *mine = neatm_xmalloc((size_t)(n ? n : 1) * sizeof *mine);
        int k = 0;
        for (int i = 0; i < n; i++)
            if (records[i].method == m)
                mine[k++] = records[i].ms_per_generation;
        fprintf(out, "    \"%s\": {\n", neatm_method_name(spec->methods[m]));
        write_aggregates(out, records, n, m, median_of(mine, k), "      ");
        fprintf(out, "\n    }%s\n", m + 1 < spec->n_methods ? "," : "");
        free(mine);
    }
    fprintf(out, "  },\n  \"records\": [\n");
    for (int i = 0; i < n; i++) {
        const run_record *r = &records[i];
        fprintf(out, "    {\"method\": \"%s\", \"run\": %d, \"seed\": %llu, \"generations\": %d, "
                     "\"solved\": %s, \"evaluations\": %lld, \"solve_generation\": %d, "
                     "\"solution_hidden_nodes\": %d, \"best_fitness\": ",
                neatm_method_name(spec->methods[r->method]), r->run,
                (unsigned long long)r->seed, r->generations, r->solved ? "true" : "false",
                r->evaluations, r->solve_generation, r->solution_hidden);
        json_number(out, r->best_fitness);
        fprintf(out, ", \"best_generation\": %d, \"ms_per_generation\": ", r->best_generation);
        json_number(out, r->ms_per_generation);
        fprintf(out, "}%s\n", i + 1 < n ? "," : "");
    }
    fprintf(out, "  ]\n}\n");
    return neatm_atomic_commit(&af);
}
