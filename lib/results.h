/* What a run records, and the files it is written to. */
#ifndef NEATM_RESULTS_H
#define NEATM_RESULTS_H

#include "neatm/spec.h"

typedef struct generation_row {
    int generation;
    double best_fitness, mean_fitness, median_fitness, best_score;
    int species;
    int best_hidden;
    double mean_hidden, mean_connections;
    double mean_sensors[2];      /* IR, ultrasonic: mean over the population */
    int best_sensors[2];         /* of the best genome */
    long long evaluations;       /* genomes evaluated so far, this generation included */
    int solved;                  /* genomes of this generation that solve the task */
    double generation_seconds;   /* timing: evaluation and reproduction */
    double wall_seconds;         /* timing: since the run started */
} generation_row;

typedef struct run_record {
    int method, run;
    uint64_t seed;
    int generations;             /* generations run */
    int solved;
    long long evaluations;       /* up to and including the first solution, else all */
    int solve_generation;        /* -1 if unsolved */
    int solution_hidden;         /* hidden nodes of the first solution */
    double best_fitness;
    int best_generation;
    double ms_per_generation;    /* median */
} run_record;

int write_generations_csv(const char *path, const generation_row *rows, int n);
int write_summary_json(const char *path, const neatm_spec *spec, int threads,
                       const run_record *records, int n, const double *generation_ms,
                       int n_generation_ms);
double median_of(double *values, int n); /* sorts values */

#endif
