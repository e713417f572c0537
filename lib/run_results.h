/* What a run records, and the files it is written to. */
#ifndef NEATM_RUN_RESULTS_H
#define NEATM_RUN_RESULTS_H

#include "neatm/experiment.h"
#include "neatm/neat.h"
#include "neatm/sim.h"
#include "neatm/spec.h"
#include "neatm/task.h"

/* The columns of a run's rows between the network's and the counts: the body's (every task's
 * genomes carry sensor genes, none without a body), then the task's own. */
#define RUN_ROLE_COLUMNS 2   /* per role of a heterogeneous team: its best fitness and sensors */
#define RUN_MAX_EXTRA \
    (4 * NEATM_MAX_SENSOR_TYPES + NEATM_MAX_TASK_COLUMNS + RUN_ROLE_COLUMNS * NEATM_MAX_BODIES)
typedef struct run_column {
    char name[64];
    int integer;                 /* written without a fraction */
} run_column;
typedef struct run_columns {
    int n;
    run_column column[RUN_MAX_EXTRA];
    int n_body;                  /* the first n_body are the body's */
    /* A team of several roles lists each role's best fitness and sensors from
     * first_role_column on; a team of one lists none (n_listed_roles 0): its row is its own. */
    int first_role_column, n_listed_roles;
    int body_types[NEATM_MAX_SENSOR_TYPES], n_body_types; /* the sensor types they are of */
} run_columns;

/* The columns of a run of this task with this def (its body's types in use). */
run_columns run_columns_of(const neatm_task *task, const neatm_neat_def *def);
/* With a team of n_roles > 1 roles, the per-role columns after them: roleK_best_fitness and
 * roleK_best_sensors for each role K. */
void run_columns_add_roles(run_columns *cols, int n_roles);
/* Their values for an evaluated population, into row->extra. */
struct generation_row;
void run_columns_fill(const run_columns *cols, const neatm_task *task, const void *params,
                      const neatm_population *pop, struct generation_row *row);

typedef struct generation_row {
    int generation;
    double best_fitness, mean_fitness, median_fitness, best_score;
    int species;
    int best_hidden;
    double mean_hidden, mean_connections;
    double extra[RUN_MAX_EXTRA]; /* the run_columns' values */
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
    double best_score;           /* task performance of that best genome */
    double final_mean_fitness;   /* mean fitness of the last generation */
    double ms_per_generation;    /* median */
    uint64_t spec_fingerprint;   /* of the spec the run was made with (spec_fingerprint) */
    /* The files beside run.txt, as written: FNV-1a of each. */
    uint64_t csv_checksum;
    int has_champion;
    uint64_t champion_checksum;
    /* The neatm that finished the run (git describe; "" from a run.txt written before it was
     * recorded). */
    char commit[48];
} run_record;

typedef struct run_state {
    generation_row *rows;        /* grown by run_state_reserve_row */
    int n_rows, cap_rows;
    /* Every generation's species, in order, species.csv's rows (run_state_add_species), and
     * the generation of each. species_unknown: a checkpoint of an older neatm, without them,
     * started this run, so it writes none. */
    neatm_species_stats *species;
    int *species_generation;
    int n_species, cap_species;
    int species_unknown;
    double *generation_ms;       /* one per row */
    neatm_genome *champion;     /* solved beats unsolved, then higher fitness */
    int has_champion;
    /* The run's team of n_roles roles (a homogeneous run: a team of one, whose team and
     * collaborator are kept but never read): the champion's team (champion is its member
     * team[r] of the role that earned it), the collaborators the next generation is evaluated
     * with, and the populations of roles 1 to n_roles - 1 (role 0's is the run's population).
     * A checkpoint and champion.genome hold a team only when there are several roles. */
    int n_roles;
    neatm_genome *team[NEATM_MAX_BODIES];
    neatm_genome *collaborator[NEATM_MAX_BODIES];
    neatm_population *role_pop[NEATM_MAX_BODIES];
} run_state;

/* Room for one more row, rows[n_rows] (and generation_ms[n_rows]), which it returns; n_rows is
 * left to the caller. Rows grow as generations are made, so a run takes memory for the
 * generations it makes, not for the spec's cap. */
generation_row *run_state_reserve_row(run_state *st);

/* Appends a population's species in generation gen (evaluated) as role's; or one row. */
void run_state_add_species(run_state *st, const neatm_population *pop, int role, int gen);
void run_state_add_species_row(run_state *st, int gen, neatm_species_stats stats);

/* DIR/METHOD/run-NN/checkpoint: everything a run needs to go on after its last finished
 * generation (its rows, champion, record so far and the population), with a format version
 * and a checksum; written through a temporary name each generation. */
int checkpoint_save(const char *path, const char *method, const run_columns *cols,
                    const run_state *st, const run_record *rec, long long evaluations,
                    const neatm_population *pop);
/* Fills st (its rows, at most `capacity` of them), rec, evaluations and *pop. On failure
 * returns -1 with a reason (naming the problem) in status. */
int checkpoint_load(const char *path, const neatm_neat_def *def, const run_columns *cols,
                    int capacity, run_state *st, run_record *rec, long long *evaluations,
                    neatm_population **pop, neatm_status *status);

/* DIR/METHOD/run-NN/run.txt: one run's record, so that a summary can be rebuilt from the run
 * folders alone (runs spread over machines with --only, or `neatm summarize`). It carries
 * the spec's fingerprint, the checksums of generations.csv and champion.genome, and its own. */
/* Writes run.txt, stamping rec->commit with this build's commit (it finished the run). */
int write_run_record(const char *path, run_record *rec, const char *method);
/* Read and verify one (its checksum; not yet the files it names). On failure -1 with the
 * reason in status, its file the path. */
int read_run_record(const char *path, run_record *rec, char *method, size_t method_size,
                    neatm_status *status);
/* The files of the run folder dir are those rec names: -1 with "PATH: reason" if not. */
int verify_run_files(const char *dir, const run_record *rec, neatm_status *status);
/* The generation_seconds column of a generations.csv, in ms; returns the count or -1. */
int read_generation_ms(const char *path, double **ms);

/* Write generations.csv and champion.genome, each giving back the checksum run.txt records. */
int write_generations_csv(const char *path, const run_columns *cols,
                          const generation_row *rows, int n, uint64_t *checksum);
/* species.csv: generation,role,species,size,min_fitness,mean_fitness,max_fitness. */
int write_species_csv(const char *path, const run_state *st);
/* A team's champion: its n genomes in one file, role 0 first (a team of one: the lone
 * genome's file). */
int save_champion_team(const char *path, neatm_genome *const *team, int n, uint64_t *checksum);
int write_summary_json(const char *path, const neatm_spec *spec, int threads,
                       const run_record *records, int n, const double *generation_ms,
                       int n_generation_ms, const char *run_root);
double median_of(double *values, int n); /* sorts values */

#endif
